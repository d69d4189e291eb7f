using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Validation.KerrObservers;

/// <summary>
/// The innermost ring of a thin disk's image, the photon ring, measured with the renderer's own transport and film rays: along
/// film lines from the predicted shadow's centre, the shadow's edge (rays that end on the horizon inside, others outside) is
/// bisected, then the line is stepped outward from it by <see cref="Step"/> px until a ray ends on the disk. That first
/// disk ray is the inner edge of the innermost ring the film resolves; its distance from the predicted critical curve is
/// what is measured.
/// </summary>
/// <remarks>
/// Outside the critical curve rays wind about the photon region before they leave; those whose way out crosses the disk
/// form its n-th order images, which crowd against the critical curve (each ~e^{−π} as far out as the one before), so the
/// innermost ring the sampling finds lies within a fraction of a pixel of the curve.
/// </remarks>
internal sealed class PhotonRingProbe(FilmMap film, CriticalCurve curve, int lines) : IGeodesicTransportConsumer
{
    /// <summary>Film step outward from the shadow's edge, pixels.</summary>
    public const double Step = 1.0 / 32;
    /// <summary>How far beyond the edge the search goes before it gives up on a line, pixels.</summary>
    public const double Reach = 8;

    public readonly List<(double X, double Y)> Edge = new(), Ring = new();
    public double WorstEdge, WorstRing;
    public long Steps;
    /// <summary>Rays that ended otherwise than on the horizon, the disk or the sky; lines whose edge was not within 2 px of the prediction; lines with no disk ray within <see cref="Reach"/>.</summary>
    public int Anomalies, LinesWithoutEdge, LinesWithoutRing;

    public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
        where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
    {
        (double cx, double cy) = curve.Centre;
        TerminationCode End(double t, double cos, double sin)
        {
            var sink = new NullSink();
            TransportResult r = transport.AdvanceScene(film.Ray(cx + t * cos, cy + t * sin), ref sink).Transport;
            Steps += r.Steps;
            if (r.Termination is not (TerminationCode.Horizon or TerminationCode.Escaped or TerminationCode.Hit)) Anomalies++;
            return r.Termination;
        }
        for (int j = 0; j < lines; j++)
        {
            double psi = 2 * Math.PI * j / lines, cos = Math.Cos(psi), sin = Math.Sin(psi);
            double predicted = curve.RadiusAlong(cos, sin);
            double lo = predicted - 2, hi = predicted + 2;
            if (End(lo, cos, sin) != TerminationCode.Horizon || End(hi, cos, sin) == TerminationCode.Horizon)
            {
                LinesWithoutEdge++; // the shadow's edge is not within 2 px of the critical curve on this line
                WorstEdge = double.PositiveInfinity;
                continue;
            }
            while (hi - lo > Step / 4)
            {
                double mid = 0.5 * (lo + hi);
                if (End(mid, cos, sin) == TerminationCode.Horizon) lo = mid; else hi = mid;
            }
            Edge.Add((cx + hi * cos, cy + hi * sin));
            WorstEdge = Math.Max(WorstEdge, curve.DistanceTo(cx + hi * cos, cy + hi * sin));
            double t = hi;
            TerminationCode end = End(t, cos, sin);
            while (end != TerminationCode.Hit && t < hi + Reach)
            {
                t += Step;
                end = End(t, cos, sin);
            }
            if (end != TerminationCode.Hit) { LinesWithoutRing++; continue; }
            Ring.Add((cx + t * cos, cy + t * sin));
            WorstRing = Math.Max(WorstRing, curve.DistanceTo(cx + t * cos, cy + t * sin));
        }
    }
}
