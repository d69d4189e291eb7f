using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry.Primitives;

/// <summary>
/// Result of a local-space primitive intersection. <see cref="T"/> is the segment parameter
/// (hit point = origin + T·delta), which is the same in world and local space because the map between
/// them is affine. Convert the normal with <see cref="PrimitiveNormals.LocalToWorld"/>.
/// </summary>
public readonly struct PrimitiveHit
{
    /// <summary>Segment parameter of the hit.</summary>
    public readonly double T;
    /// <summary>Unit outward normal in local space (for the planar primitives always +y, whichever side was hit).</summary>
    public readonly Double3 LocalNormal;
    /// <summary>Surface coordinates; the convention is documented on each primitive.</summary>
    public readonly double U, V;

    public PrimitiveHit(double t, Double3 localNormal, double u, double v)
    {
        T = t; LocalNormal = localNormal; U = u; V = v;
    }
}
