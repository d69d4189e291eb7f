using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// A metric's geodesic acceleration written once over <see cref="IDoubleLanes{TSelf}"/>, so one source integrates one
/// ray (<see cref="ScalarLanes"/>) or several rays per register (<see cref="Lanes256"/>, <see cref="Lanes512"/>) with the
/// same IEEE operations, hence the same bits, in every lane. Implemented by structs, used through generic parameters.
/// </summary>
public interface IGeodesicLaneField
{
    /// <summary>−Γ^μ_αβ k^α k^β at chart position (t, x, y, z) for tangent k, lane by lane (nothing depends on t).</summary>
    void Acceleration<T>(T x, T y, T z, T k0, T k1, T k2, T k3, out T a0, out T a1, out T a2, out T a3)
        where T : struct, IDoubleLanes<T>;

    /// <summary>
    /// |g(k, k)|/(k^t)², the transport's null-violation measure, lane by lane, and the orbital radius at x (what
    /// <see cref="IMetricField.OrbitalRadius"/> and the horizon test read).
    /// </summary>
    void NullViolation<T>(T x, T y, T z, T k0, T k1, T k2, T k3, out T violation, out T orbitalRadius) where T : struct, IDoubleLanes<T>;
}
