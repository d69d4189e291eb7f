using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>Closest surface hit of one segment.</summary>
public struct GeometryHit
{
    /// <summary>Chord parameter of the hit in [0, 1] (point = A + T·(B − A)).</summary>
    public double T;
    public Double3 Position;
    /// <summary>
    /// Unit world geometric normal (not yet flipped towards the ray): outward for analytic primitives, the
    /// triangle's counter-clockwise face normal for meshes.
    /// </summary>
    public Double3 Normal;
    public int InstanceIndex;
    /// <summary>Triangle index in the instance's mesh, or −1 for analytic primitives.</summary>
    public int PrimitiveId;
    /// <summary>Analytic primitives: the primitive's surface parameters. Meshes: barycentric weights of the triangle's corners 1 and 2.</summary>
    public double U, V;
}
