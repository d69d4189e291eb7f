using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>The thin disk: where a step crosses the disk plane inside the disk, and the emitter's frequency there.</summary>
public readonly partial struct GeodesicTransport<TMetric, TIntegrator>
    where TMetric : struct, IMetricField
    where TIntegrator : struct, IIntegrator<RayState4>
{
    /// <summary>
    /// Where the step from scene point <paramref name="a"/> to <paramref name="end"/> crosses z = 0 inside the disk:
    /// a sign change of the embedded z on the dense output, located by the Illinois (modified regula falsi) method,
    /// which keeps the bracket and converges superlinearly, stopped when the bracket is under 10⁻¹³ of the step
    /// (bisection's 60 halvings reached the same point at several times the cost), or after 60 iterations.
    /// </summary>
    private bool DiskCrossing(ref TIntegrator integrator, Double3 a, in RayState4 end, out double theta, out RayState4 at, out double radius)
    {
        theta = 1; at = end; radius = 0;
        double z0 = a.Z, z1 = _metric.ToScene(in end.X, out _).Z;
        if (!(z0 > 0 && z1 <= 0) && !(z0 < 0 && z1 >= 0)) return false;
        double lo = 0, hi = 1, zLo = z0, zHi = z1;
        int kept = 0; // which end the last update kept (−1 lo, +1 hi): Illinois halves the value of an end kept twice
        for (int i = 0; i < 60 && hi - lo > 1e-13 && zHi != 0; i++)
        {
            double mid = (lo * zHi - hi * zLo) / (zHi - zLo);
            if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
            double z = _metric.ToScene(integrator.Interpolate(mid).X, out _).Z;
            if (z == 0) { lo = hi = mid; zHi = 0; break; }
            if ((z > 0) == (zLo > 0))
            {
                lo = mid; zLo = z;
                if (kept == 1) zHi *= 0.5;
                kept = 1;
            }
            else
            {
                hi = mid; zHi = z;
                if (kept == -1) zLo *= 0.5;
                kept = -1;
            }
        }
        theta = hi;
        at = theta >= 1 ? end : integrator.Interpolate(theta);
        _metric.ToScene(in at.X, out int side);
        radius = _metric.OrbitalRadius(in at.X);
        return side > 0 && _disk.Contains(radius);
    }

    /// <summary>g(k, u_em) of the Keplerian emitter at the crossing (NaN where its orbit is not timelike).</summary>
    private double EmitterFrequency(in RayState4 at, double radius)
    {
        _metric.Metric(in at.X, out Metric4 g);
        return ObserverTetrad.TryFourVelocity(in _metric, in g, in at.X, ObserverKind.Circular, radius, out Vector4d u, out _)
            ? g.Dot(in at.K, in u) : double.NaN;
    }

    /// <summary>
    /// Records a disk hit: where (r), when (the coordinate-time lag <paramref name="rayTime"/> of the crossing behind the
    /// camera), the Keplerian Ω of the emitter there (what turns a disk pattern), and g = ν_obs/ν_emit.
    /// </summary>
    private void RecordDiskHit(ref GeodesicResult result, in RayState4 at, double radius, double rayTime, double observerFrequency)
    {
        result.Transport.HitDisk = true;
        result.Transport.DiskRadius = radius;
        result.Transport.DiskTime = rayTime;
        result.Transport.DiskAngularVelocity = _metric.KeplerianAngularVelocity(radius);
        result.DiskFrequencyRatio = observerFrequency / EmitterFrequency(in at, radius);
    }
}
