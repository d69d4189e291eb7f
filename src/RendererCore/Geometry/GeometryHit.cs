using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>Closest surface hit of one segment.</summary>
public struct GeometryHit
{
    /// <summary>Chord parameter of the hit in [0, 1] (point = A + T·(B − A)).</summary>
    public double T;
    public Double3 Position;
    /// <summary>Unit world normal, outward from the surface (not yet flipped towards the ray).</summary>
    public Double3 Normal;
    public int InstanceIndex;
    public double U, V;
}
