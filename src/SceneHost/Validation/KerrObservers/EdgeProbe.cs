using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Validation.KerrObservers;

/// <summary>
/// Measures a camera's shadow edge with the renderer's own transport (built by TransportSelector from the scene's metric and
/// camera, as `render` builds it) and film rays (PinholeCamera): along film lines from the predicted shadow's centre, the
/// boundary between rays that end on the horizon and rays that escape is bisected to <c>resolution</c> pixels.
/// </summary>
/// <remarks>
/// In vacuum Kerr seen from outside the photon region, the captured directions are exactly the inside of the critical curve,
/// so each line crosses the boundary once. The bisection starts from the predicted crossing ± 2 px and widens the bracket
/// (doubling) until its ends are captured and escaped, so a wrong edge is found wherever it is. Rays that end otherwise
/// (max steps, numerical failure) are counted as anomalies: the case fails on any.
/// </remarks>
internal sealed class EdgeProbe(FilmMap film, CriticalCurve curve, int lines, double resolution) : IGeodesicTransportConsumer
{
    public readonly List<(double X, double Y)> Measured = new();
    public double WorstDistance;
    public long Steps;
    public int Anomalies;
    public string FirstAnomaly = "";

    public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
        where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
    {
        (double cx, double cy) = curve.Centre;
        bool Captured(double t, double cos, double sin)
        {
            var sink = new NullSink();
            TransportResult r = transport.AdvanceScene(film.Ray(cx + t * cos, cy + t * sin), ref sink).Transport;
            Steps += r.Steps;
            if (r.Termination is not (TerminationCode.Horizon or TerminationCode.Escaped))
            {
                if (Anomalies++ == 0) FirstAnomaly = $"{r.Termination} at film ({cx + t * cos:F3}, {cy + t * sin:F3})";
                return true;
            }
            return r.Termination == TerminationCode.Horizon;
        }
        for (int j = 0; j < lines; j++)
        {
            double psi = 2 * Math.PI * j / lines, cos = Math.Cos(psi), sin = Math.Sin(psi);
            double predicted = curve.RadiusAlong(cos, sin);
            double lo = Math.Max(0, predicted - 2), hi = predicted + 2;
            for (double w = 2; w < 1e4 && lo > 0 && !Captured(lo, cos, sin); w *= 2) lo = Math.Max(0, predicted - 2 * w);
            for (double w = 2; w < 1e4 && Captured(hi, cos, sin); w *= 2) hi = predicted + 2 * w;
            while (hi - lo > resolution)
            {
                double mid = 0.5 * (lo + hi);
                if (Captured(mid, cos, sin)) lo = mid; else hi = mid;
            }
            double t = 0.5 * (lo + hi);
            (double x, double y) = (cx + t * cos, cy + t * sin);
            Measured.Add((x, y));
            WorstDistance = Math.Max(WorstDistance, curve.DistanceTo(x, y));
        }
    }
}
