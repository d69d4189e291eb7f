using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity;

/// <summary>
/// Tier-2 transport: integrates a null geodesic of <typeparamref name="TMetric"/> with
/// <typeparamref name="TIntegrator"/> (adaptive when it has an error estimate) and streams one
/// <see cref="RaySeg"/> per accepted step in the scene's Euclidean embedding (<see cref="IMetricField.ToScene"/>),
/// so geometry, broadphase and shading stay metric-agnostic.
/// </summary>
/// <remarks>
/// RadiusBound: each step's embedded path is sampled at five points of the integrator's dense output
/// (θ = 0, ¼, ½, ¾, 1). With L the sampled polyline length, d the largest sample distance from the chord and
/// K the largest discrete curvature |P₋ − 2P + P₊|/Δs², the bound is max(2d, K·L²/8)·(1 + 10⁻³) + 10⁻⁹(1 + L)
/// (the capsule lemma of <see cref="EnvelopeBound"/> with sampled rather than guaranteed curvature, doubled
/// deviation for what the samples miss). Conservative for smoothly bending steps, not a proof.
/// Termination: <see cref="TerminationCode.Horizon"/> when r ≤ r₊(1 + margin); <see cref="TerminationCode.Escaped"/>
/// beyond the escape radius moving outward; <see cref="TerminationCode.MaxSteps"/>;
/// <see cref="TerminationCode.NumericalFailure"/> for a non-finite state; <see cref="TerminationCode.Stopped"/>
/// when the sink declines a segment.
/// </remarks>
public readonly struct GeodesicTransport<TMetric, TIntegrator> : IRayTransport
    where TMetric : struct, IMetricField
    where TIntegrator : struct, IIntegrator<RayState4>
{
    private readonly TMetric _metric;
    private readonly GeodesicSettings _settings;

    public GeodesicTransport(TMetric metric, GeodesicSettings settings)
    {
        _metric = metric; _settings = settings;
    }

    public TMetric Metric => _metric;
    public GeodesicSettings Settings => _settings;

    /// <summary>
    /// Launches from a scene ray in a Cartesian chart: x = (0, position), spatial k = direction, k^t solved
    /// for a null vector in the <see cref="GeodesicSettings.TimeDirection"/> sense. This is a coordinate-basis
    /// launch (no observer tetrad); other charts need a <see cref="RayState4"/> from a camera.
    /// </summary>
    /// <exception cref="NotSupportedException">The metric's chart is not Cartesian.</exception>
    public TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink =>
        Advance(LaunchFromScene(in start), ref sink, start.PathLength).Transport;

    /// <summary>The chart state <see cref="Advance{TSink}(RayState3, ref TSink)"/> starts from.</summary>
    public RayState4 LaunchFromScene(in RayState3 start)
    {
        if (_metric.Chart != MetricChart.Cartesian)
            throw new NotSupportedException($"scene-ray launch needs a Cartesian chart, not {_metric.Chart}; start from a RayState4");
        Double3 p = start.Position, d = start.Direction;
        var s = new RayState4(new Vector4d(0, p.X, p.Y, p.Z), new Vector4d(_settings.TimeDirection * d.Length(), d.X, d.Y, d.Z));
        new NullProjector().Project(in _metric, ref s);
        s.ConstraintDrift = 0;
        return s;
    }

    /// <summary>Advances a chart state, streaming segments; <paramref name="traveled"/> is the path length so far.</summary>
    public GeodesicResult Advance<TSink>(in RayState4 start, ref TSink sink, double traveled = 0) where TSink : struct, ISegmentSink
    {
        TIntegrator integrator = default;
        var system = new GeodesicSystem<TMetric>(_metric);
        var controller = new AdaptiveStepController(_settings.MinStep, _settings.MaxStep, _settings.Tolerance, _settings.Tolerance);
        GeodesicResult result = default;
        RayState4 y = start;
        Double3 a = _metric.ToScene(in y.X, out int side);
        double h = _settings.InitialStep, speed = 0;
        int steps = 0, segments = 0;
        TerminationCode code = TerminationCode.MaxSteps;

        if (!y.IsFinite()) code = TerminationCode.NumericalFailure;
        else if (_metric.IsInsideHorizon(in y.X, _settings.HorizonMargin)) code = TerminationCode.Horizon;
        else
            while (steps < _settings.MaxSteps)
            {
                if (_settings.MaxStepFractionOfRadius > 0 && speed > 0)
                    h = Math.Min(h, Math.Max(_settings.MinStep, _settings.MaxStepFractionOfRadius * Math.Max(a.Length(), 1) / speed));
                RayState4 next = controller.Advance(ref integrator, ref system, in y, h, out AdaptiveStepReport report);
                steps++;
                h = report.NextStep;
                if (!next.IsFinite()) { code = TerminationCode.NumericalFailure; break; }

                double before = traveled;
                RaySeg segment = SampleSegment(in integrator, in next, a, traveled, out Double3 beforeEnd, out side);
                traveled = segment.TraveledB;
                if (report.StepTaken > 0) speed = (traveled - before) / report.StepTaken;
                next.ConstraintDrift = Math.Max(next.ConstraintDrift, NullDrift(in next));
                if (_settings.ProjectEverySteps > 0 && steps % _settings.ProjectEverySteps == 0)
                    new NullProjector().Project(in _metric, ref next);
                y = next;
                a = segment.B;

                if (!double.IsFinite(segment.RadiusBound)) { code = TerminationCode.NumericalFailure; break; }
                segments++;
                if (!sink.Accept(in segment)) { code = TerminationCode.Stopped; break; }
                if (_metric.IsInsideHorizon(in y.X, _settings.HorizonMargin)) { code = TerminationCode.Horizon; break; }
                double r = segment.B.Length();
                if (r >= _settings.EscapeRadius && r > beforeEnd.Length()) { code = TerminationCode.Escaped; break; }
            }

        result.Transport.Termination = code;
        result.Transport.Steps = steps;
        result.Transport.Segments = segments;
        result.Transport.RejectedSteps = controller.RejectedSteps;
        result.Transport.Final = new RayState3(a, SceneDirection(in y, a), traveled);
        result.Final = y;
        result.Side = side;
        return result;
    }

    private double NullDrift(in RayState4 s)
    {
        _metric.Metric(in s.X, out Metric4 g);
        return Math.Abs(g.Norm(in s.K)) / (s.K[0] * s.K[0]);
    }

    private RaySeg SampleSegment(in TIntegrator integrator, in RayState4 end, Double3 a, double traveled,
        out Double3 beforeEnd, out int side)
    {
        Double3 p1 = _metric.ToScene(integrator.Interpolate(0.25).X, out _);
        Double3 p2 = _metric.ToScene(integrator.Interpolate(0.5).X, out _);
        Double3 p3 = _metric.ToScene(integrator.Interpolate(0.75).X, out _);
        Double3 b = _metric.ToScene(in end.X, out side);
        double s1 = (p1 - a).Length(), s2 = (p2 - p1).Length(), s3 = (p3 - p2).Length(), s4 = (b - p3).Length();
        double length = s1 + s2 + s3 + s4;
        double deviation = Math.Max(DistanceToChord(p1, a, b), Math.Max(DistanceToChord(p2, a, b), DistanceToChord(p3, a, b)));
        double k = Math.Max(Curvature(a, p1, p2, s1, s2), Math.Max(Curvature(p1, p2, p3, s2, s3), Curvature(p2, p3, b, s3, s4)));
        double radius = length == 0 ? 0
            : Math.Max(2 * deviation, k * length * length / 8) * (1 + EnvelopeBound.RelativeSlack)
              + EnvelopeBound.AbsoluteSlack * (1 + length);
        beforeEnd = p3;
        return new RaySeg(a, b, traveled + length, radius);
    }

    private static double Curvature(Double3 p0, Double3 p1, Double3 p2, double s01, double s12)
    {
        double ds = 0.5 * (s01 + s12);
        return ds > 0 ? (p2 - p1 * 2 + p0).Length() / (ds * ds) : 0;
    }

    private static double DistanceToChord(Double3 p, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double len2 = Double3.Dot(ab, ab);
        double t = len2 > 0 ? Math.Clamp(Double3.Dot(p - a, ab) / len2, 0, 1) : 0;
        return (p - (a + ab * t)).Length();
    }

    /// <summary>Unit scene direction of motion, by a central difference of the embedding along k.</summary>
    private Double3 SceneDirection(in RayState4 s, Double3 at)
    {
        double kNorm = Math.Abs(s.K[1]) + Math.Abs(s.K[2]) + Math.Abs(s.K[3]);
        if (!(kNorm > 0)) return default;
        double eps = 1e-6 * (1 + Math.Abs(s.X[1]) + Math.Abs(s.X[2]) + Math.Abs(s.X[3])) / kNorm;
        Double3 plus = _metric.ToScene(Vector4d.AddScaled(in s.X, in s.K, eps), out _);
        Double3 minus = _metric.ToScene(Vector4d.AddScaled(in s.X, in s.K, -eps), out _);
        Double3 d = plus - minus;
        double len = d.Length();
        return len > 0 ? d / len : default;
    }
}
