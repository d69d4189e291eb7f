using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Null projection: keeps x and the spatial k^i and re-solves g_tt(k^t)² + 2g_ti k^i k^t + g_ij k^i k^j = 0
/// for k^t, taking the root nearer the current k^t (so time orientation is kept). Records the pre-projection
/// |g(k,k)|/(k^t)² (scale-free) in <see cref="RayState4.ConstraintDrift"/> as a running maximum. Where no real
/// root exists, or g_tt ≈ 0 (ergosurface, horizon: k^t is then ill-determined), the state is left unchanged.
/// </summary>
public struct NullProjector : IConstraintProjector
{
    public void Project<TMetric>(in TMetric metric, ref RayState4 state) where TMetric : struct, IMetricField
    {
        metric.Metric(in state.X, out Metric4 g);
        ref Vector4d k = ref state.K;
        double kt = k[0];
        double drift = Math.Abs(g.Norm(in k)) / (kt * kt);
        if (drift > state.ConstraintDrift) state.ConstraintDrift = drift;

        double A = g[0, 0];
        double B = 2 * (g[0, 1] * k[1] + g[0, 2] * k[2] + g[0, 3] * k[3]);
        double C = g[1, 1] * k[1] * k[1] + g[2, 2] * k[2] * k[2] + g[3, 3] * k[3] * k[3]
            + 2 * (g[1, 2] * k[1] * k[2] + g[1, 3] * k[1] * k[3] + g[2, 3] * k[2] * k[3]);
        double disc = B * B - 4 * A * C;
        if (!(disc >= 0) || Math.Abs(A) < 1e-6 * (Math.Abs(B) + Math.Sqrt(Math.Abs(C)) + 1e-300)) return;
        // Cancellation-free roots: q = −(B + sign(B)√disc)/2, roots q/A and C/q.
        double q = -0.5 * (B + Math.CopySign(Math.Sqrt(disc), B));
        double r1 = q / A, r2 = q != 0 ? C / q : r1;
        double best = Math.Abs(r1 - kt) <= Math.Abs(r2 - kt) ? r1 : r2;
        if (double.IsFinite(best)) k[0] = best;
    }
}
