using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Restores a constraint on the state after a step (e.g. g(k,k) = 0 for light), and records how far the
/// state had drifted in <see cref="RayState4.ConstraintDrift"/>. Implemented by structs.
/// </summary>
public interface IConstraintProjector
{
    /// <summary>Projects <paramref name="state"/> (with contravariant K) back onto the constraint.</summary>
    void Project<TMetric>(in TMetric metric, ref RayState4 state) where TMetric : struct, IMetricField;
}
