using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// A ray/triangle hit on a bounded segment A→B: the point is A + <see cref="T"/>·(B − A), t ∈ [0, 1], and
/// also (1 − U − V)·v0 + U·v1 + V·v2 for the triangle's corners (up to rounding).
/// </summary>
public readonly struct MeshHit
{
    /// <summary>Index of the triangle in its <see cref="TriangleMesh"/>.</summary>
    public readonly int Triangle;
    /// <summary>Segment parameter of the hit, in [0, 1].</summary>
    public readonly double T;
    /// <summary>Barycentric weight of the triangle's second corner (v1).</summary>
    public readonly double U;
    /// <summary>Barycentric weight of the triangle's third corner (v2).</summary>
    public readonly double V;

    /// <summary>The BLAS leaf slot the hit was found in, plus one (0: not known); see <see cref="TriangleBvh.Corners"/>.</summary>
    internal readonly int SlotPlusOne;

    public MeshHit(int triangle, double t, double u, double v) { Triangle = triangle; T = t; U = u; V = v; SlotPlusOne = 0; }

    internal MeshHit(int triangle, double t, double u, double v, int slot) : this(triangle, t, u, v) { SlotPlusOne = slot + 1; }

    /// <summary>The hit point on the segment a→b it was found on.</summary>
    public Double3 PointOn(Double3 a, Double3 b) => a + (b - a) * T;
}
