using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>The integration loop: adaptive or fixed steps along the geodesic, exact runs through flat space, the ends a ray can reach.</summary>
public readonly partial struct GeodesicTransport<TMetric, TIntegrator>
    where TMetric : struct, IMetricField
    where TIntegrator : struct, IIntegrator<RayState4>
{
    private GeodesicResult Run<TSink, TStarts>(in RayState4 start, ref TSink sink, ref TStarts starts, double traveled, double observerFrequency)
        where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<GeodesicSegmentStart>
    {
        TIntegrator integrator = default;
        var system = new GeodesicSystem<TMetric>(_metric);
        var controller = AdaptiveStepController.Prevalidated(_settings.MinStep, _settings.MaxStep, _settings.Tolerance, _settings.Tolerance);
        GeodesicResult result = default;
        RayState4 y = start;
        _metric.Metric(in y.X, out Metric4 g0);
        double infinityFrequency = g0.Apply(in y.K)[0]; // g(k, ξ_t) = p_t, conserved
        if (double.IsNaN(observerFrequency)) observerFrequency = infinityFrequency;
        result.InfinityFrequencyRatio = observerFrequency / infinityFrequency;
        result.DiskFrequencyRatio = double.NaN;
        bool fixedStep = !default(TIntegrator).HasErrorEstimate;
        // a: the ray's position in the metric's own frame (radii, disk plane); segments go out placed in the scene.
        Double3 a = _metric.ToScene(in y.X, out int side);
        bool radiusScaled = _settings.MaxStepFractionOfRadius > 0;
        double h = _settings.InitialStep, speed = 0;
        if (radiusScaled && !fixedStep)
        {
            // Far from the hole a tiny first trial only costs a run of growing steps: start at a tenth of r.
            speed = SceneSpeed(in y);
            if (speed > 0) h = Math.Min(_settings.MaxStep, Math.Max(h, InitialStepFractionOfRadius * Math.Max(a.Length(), 1) / speed));
        }
        int steps = 0, segments = 0;
        double drift = 0;
        TerminationCode code = TerminationCode.MaxSteps;

        if (!y.IsFinite()) code = TerminationCode.NumericalFailure;
        else if (_metric.IsInsideHorizon(in y.X, _settings.HorizonMargin)) code = TerminationCode.Horizon;
        else
            while (steps < _settings.MaxSteps)
            {
                // Flat runs skip the disk and horizon tests: metrics that report flat space have neither (Gordon media).
                if (_metric.Chart == MetricChart.Cartesian && !_disk.Enabled)
                {
                    RayState4 before = y;
                    double traveledBefore = traveled, lambdaBefore = y.Lambda;
                    if (FlatRun(ref y, ref a, ref traveled, out RaySeg straight))
                    {
                        steps++;
                        segments++;
                        integrator.Reset();
                        starts.SegmentStart(new GeodesicSegmentStart(in before, traveledBefore, y.Lambda - lambdaBefore), steps);
                        if (!sink.Accept(Placed(in straight, side))) { code = TerminationCode.Stopped; break; }
                        double rOut = straight.B.Length();
                        if (rOut >= _settings.EscapeRadius * (1 - 1e-12) && rOut > straight.A.Length()) { code = TerminationCode.Escaped; break; }
                        continue;
                    }
                }
                // A fixed-step method gets its nominal step back each time, so the radius cap can shrink it near
                // the hole without keeping it small once the ray climbs out again.
                if (fixedStep) h = _settings.InitialStep;
                if (radiusScaled && speed > 0)
                    h = Math.Min(h, Math.Max(_settings.MinStep, _settings.MaxStepFractionOfRadius * Math.Max(a.Length(), 1) / speed));
                RayState4 next = controller.Advance(ref integrator, ref system, in y, h, out AdaptiveStepReport report);
                steps++;
                h = report.NextStep;
                if (!next.IsFinite()) { code = TerminationCode.NumericalFailure; break; }

                double startTraveled = traveled;
                int startSide = side;
                if (_disk.Enabled && DiskCrossing(ref integrator, a, in next, out double theta, out RayState4 at, out double radius))
                {
                    RaySeg last = SampleSegment(ref integrator, in at, theta, a, traveled, out _, out side);
                    segments++;
                    starts.SegmentStart(new GeodesicSegmentStart(in y, startTraveled, theta * report.StepTaken), steps);
                    traveled = last.TraveledB;
                    y = at;
                    a = last.B;
                    if (!sink.Accept(Placed(in last, startSide))) { code = TerminationCode.Stopped; break; }
                    code = TerminationCode.Hit;
                    RecordDiskHit(ref result, in at, radius, at.X[0] - start.X[0], observerFrequency);
                    break;
                }
                RaySeg segment = SampleSegment(ref integrator, in next, 1, a, traveled, out Double3 beforeEnd, out side);
                traveled = segment.TraveledB;
                if (report.StepTaken > 0) speed = (traveled - startTraveled) / report.StepTaken;
                // Kept outside the state until the end: writing it into y would break the FSAL match of the next step.
                double violation = NullDrift(in next);
                drift = Math.Max(drift, violation);
                if (!(violation <= BlownUpNullViolation)) { code = TerminationCode.NumericalFailure; break; }
                if (_settings.ProjectEverySteps > 0 && steps % _settings.ProjectEverySteps == 0)
                    new NullProjector().Project(in _metric, ref next);
                RayState4 segmentStart = y;
                y = next;
                if (radiusScaled && !fixedStep)
                {
                    // Moving inward, the error-optimal step shrinks like r^(7/6)…r^(4/3) (see remarks); the
                    // controller only sees the last step's error, so anticipate the trend instead of paying a rejection.
                    double r0 = Math.Max(a.Length(), 1), r1 = Math.Max(segment.B.Length(), 1);
                    if (r1 < r0) { double q = r1 / r0; h = Math.Max(_settings.MinStep, h * q * Math.Sqrt(Math.Sqrt(q))); }
                }
                a = segment.B;

                if (!double.IsFinite(segment.RadiusBound)) { code = TerminationCode.NumericalFailure; break; }
                segments++;
                starts.SegmentStart(new GeodesicSegmentStart(in segmentStart, startTraveled, report.StepTaken), steps);
                if (!sink.Accept(Placed(in segment, startSide))) { code = TerminationCode.Stopped; break; }
                if (_metric.IsInsideHorizon(in y.X, _settings.HorizonMargin)) { code = TerminationCode.Horizon; break; }
                double r = segment.B.Length();
                if (r >= _settings.EscapeRadius && r > beforeEnd.Length()) { code = TerminationCode.Escaped; break; }
            }

        Finish(ref result, code, steps, segments, controller.RejectedSteps, a, ref y, traveled, side, drift);
        return result;
    }

    /// <summary>What the ray ended in and how it got there, once the loop has stopped.</summary>
    private void Finish(ref GeodesicResult result, TerminationCode code, int steps, int segments, int rejected, Double3 a,
        ref RayState4 y, double traveled, int side, double drift)
    {
        result.Transport.Termination = code;
        result.Transport.Steps = steps;
        result.Transport.Segments = segments;
        result.Transport.RejectedSteps = rejected;
        result.Transport.Final = new RayState3(_placement.PointToScene(a), _placement.VectorToScene(SceneDirection(in y)), traveled);
        result.Transport.Universe = UniverseOf(side);
        result.Transport.FrequencyRatio = result.HitDisk ? result.DiskFrequencyRatio
            : code == TerminationCode.Escaped ? result.InfinityFrequencyRatio : double.NaN;
        y.ConstraintDrift = Math.Max(y.ConstraintDrift, drift);
        result.Transport.MaxConstraintDrift = y.ConstraintDrift;
        result.Final = y;
    }

    /// <summary>
    /// Where the metric reports flat space ahead (<see cref="IMetricField.FlatRunLength"/>), the geodesic is the
    /// straight line x + λk with k constant: advance along it in one exact segment, to the flat region's end or the
    /// escape sphere, whichever comes first. False (state untouched) when there is no run worth taking.
    /// </summary>
    private bool FlatRun(ref RayState4 y, ref Double3 a, ref double traveled, out RaySeg segment)
    {
        segment = default;
        double run = _metric.FlatRunLength(in y.X, in y.K);
        if (!(run > 0)) return false;
        var v = new Double3(y.K[1], y.K[2], y.K[3]);
        double speed = v.Length();
        if (!(speed > 0)) return false;
        Double3 d = v / speed;
        // Exit of the escape sphere |p| = R along the line (the ray is inside it, or outside and moving in).
        double R = _settings.EscapeRadius, pd = Double3.Dot(a, d), c = Double3.Dot(a, a) - R * R, disc = pd * pd - c;
        if (disc > 0) run = Math.Min(run, -pd + Math.Sqrt(disc));
        if (!double.IsFinite(run) || run <= 1e-9 * (1 + a.Length())) return false;
        double dl = run / speed;
        y = new RayState4(Vector4d.AddScaled(in y.X, in y.K, dl), in y.K, y.Lambda + dl, y.ConstraintDrift);
        Double3 b = _metric.ToScene(in y.X, out _);
        segment = new RaySeg(a, b, traveled + run, EnvelopeBound.AbsoluteSlack * (1 + run));
        traveled += run;
        a = b;
        return true;
    }

    /// <summary>Scene length per unit affine parameter at the launch, |dx_scene/dλ|.</summary>
    private double SceneSpeed(in RayState4 s)
    {
        double speed = SceneDifference(in s, out double eps).Length() / (2 * eps);
        return double.IsFinite(speed) ? speed : 0;
    }

    private double NullDrift(in RayState4 s)
    {
        _metric.Metric(in s.X, out Metric4 g);
        return Math.Abs(g.Norm(in s.K)) / (s.K[0] * s.K[0]);
    }
}
