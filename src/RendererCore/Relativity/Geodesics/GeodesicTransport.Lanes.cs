using System;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Several rays per SIMD register: <see cref="Run{TSink, TStarts}"/>'s loop for one ray per lane, the Dormand–Prince
/// stages of all lanes in one <see cref="GeodesicLaneStepper{T}"/> step, each lane with its own step size, accept or
/// reject, segments and end; a lane whose ray has ended takes the feed's next ray. Each ray gets the bits
/// <see cref="AdvanceScene{TSink, TStarts}(RayState3, ref TSink, ref TStarts)"/> gives it (the lane arithmetic is the
/// scalar operation sequence; step control, segment sampling and disk crossings run per lane on the scalar code, fed the
/// lane's stages through <see cref="DormandPrince5{TState}"/>'s dense output).
/// </summary>
public readonly partial struct GeodesicTransport<TMetric, TIntegrator>
    where TMetric : struct, IMetricField
    where TIntegrator : struct, IIntegrator<RayState4>
{
    /// <summary>
    /// Whether <see cref="AdvanceLanes{TFeed}"/> integrates several rays per register here: Kerr–Schild with DOPRI5
    /// (the metric with a lane form, <see cref="KerrSchildLaneField"/>) on a CPU with 256- or 512-bit vectors. Otherwise it
    /// runs the rays one at a time, in feed order, on lane 0.
    /// </summary>
    public static bool RunsLanes =>
        typeof(TMetric) == typeof(KerrSchildMetric) && typeof(TIntegrator) == typeof(DormandPrince5<RayState4>)
        && (Vector512.IsHardwareAccelerated || Vector256.IsHardwareAccelerated);

    /// <summary>
    /// Integrates the feed's scene rays until it has no more, several at once where <see cref="RunsLanes"/> (8 lanes
    /// with AVX-512, 4 with AVX2), each with exactly the calls and result of <see cref="AdvanceScene{TSink, TStarts}(RayState3, ref TSink, ref TStarts)"/>.
    /// </summary>
    public void AdvanceLanes<TFeed>(ref TFeed feed) where TFeed : struct, IGeodesicRayFeed
    {
        if (!RunsLanes) { AdvanceOneByOne(ref feed); return; }
        if (Vector512.IsHardwareAccelerated) RunLanes<Lanes512, TFeed>(ref feed);
        else RunLanes<Lanes256, TFeed>(ref feed);
    }

    /// <summary><see cref="AdvanceLanes{TFeed}"/> with lanes of type <typeparamref name="T"/> (tests pick the width; <see cref="ScalarLanes"/> runs one lane).</summary>
    /// <exception cref="NotSupportedException">The metric has no lane form or the integrator is not DOPRI5.</exception>
    public void AdvanceLanes<T, TFeed>(ref TFeed feed) where T : struct, IDoubleLanes<T> where TFeed : struct, IGeodesicRayFeed
    {
        if (typeof(TMetric) != typeof(KerrSchildMetric) || typeof(TIntegrator) != typeof(DormandPrince5<RayState4>))
            throw new NotSupportedException($"lane-parallel transport needs KerrSchildMetric with DOPRI5, not {typeof(TMetric).Name} with {typeof(TIntegrator).Name}");
        RunLanes<T, TFeed>(ref feed);
    }

    private void AdvanceOneByOne<TFeed>(ref TFeed feed) where TFeed : struct, IGeodesicRayFeed
    {
        while (feed.TryNext(0, out RayState3 ray))
        {
            var sink = new LaneSink<TFeed>(feed);
            GeodesicResult r = AdvanceScene(ray, ref sink, ref sink);
            feed = sink.Feed;
            feed.Finished(0, in r);
        }
    }

    /// <summary>Lane 0 of a feed as a segment and start sink (the one-ray-at-a-time fallback).</summary>
    private struct LaneSink<TFeed>(TFeed feed) : ISegmentSink, ISegmentStartSink<GeodesicSegmentStart> where TFeed : struct, IGeodesicRayFeed
    {
        public TFeed Feed = feed;
        public bool Accept(in RaySeg segment) => Feed.Accept(0, in segment);
        public void SegmentStart(in GeodesicSegmentStart start, int steps) => Feed.SegmentStart(0, in start, steps);
    }

    private void RunLanes<T, TFeed>(ref TFeed feed) where T : struct, IDoubleLanes<T> where TFeed : struct, IGeodesicRayFeed
    {
        var field = new KerrSchildLaneField(in Unsafe.As<TMetric, KerrSchildMetric>(ref Unsafe.AsRef(in _metric)));
        var system = new GeodesicSystem<TMetric>(_metric);
        var controller = AdaptiveStepController.Prevalidated(_settings.MinStep, _settings.MaxStep, _settings.Tolerance, _settings.Tolerance);
        int n = T.Count;
        LaneRays rays = default;
        GeodesicLaneStepper<T> stepper = default;
        RayLanes<T> y = default, k1 = default;
        T h = T.Broadcast(_settings.InitialStep);
        TIntegrator integrator = default;
        ref readonly KerrSchildMetric kerr = ref Unsafe.As<TMetric, KerrSchildMetric>(ref Unsafe.AsRef(in _metric));
        double horizon = HorizonStop.Radius(kerr.HorizonRadius, kerr.PhotonOrbitRadius, _settings.HorizonMargin);
        T ax = default, ay = default, az = default; // each lane's scene point, where its next segment starts
        int active = 0;
        for (int lane = 0; lane < n; lane++)
            if (Refill(lane, ref rays[lane], ref feed, ref y, ref h)) { active++; ax[lane] = rays[lane].A.X; ay[lane] = rays[lane].A.Y; az[lane] = rays[lane].A.Z; }
        while (active > 0)
        {
            // A new ray or a null-projected state needs f(y): the scalar system's, which is the lane form's bit for bit and
            // costs one lane's share instead of a whole vector evaluation (projection every 8 steps would need one nearly
            // every iteration somewhere among 8 lanes).
            for (int lane = 0; lane < n; lane++)
                if (rays[lane].Active && rays[lane].NeedsSlope) { k1.Set(lane, system.Derivative(in rays[lane].Y)); rays[lane].NeedsSlope = false; }
            stepper.Step(in field, in y, in k1, h, _settings.Tolerance, _settings.Tolerance, out T error);
            // Every lane's segment, null violation and radius as if its step were taken (a rejected lane's are not used).
            stepper.Segment(ax, ay, az, _settings.Tolerance, out LaneSegment<T> segment);
            field.NullViolation(stepper.Y1.X1, stepper.Y1.X2, stepper.Y1.X3, stepper.Y1.K0, stepper.Y1.K1, stepper.Y1.K2, stepper.Y1.K3,
                out T violation, out T radius);
            for (int lane = 0; lane < n; lane++)
            {
                ref LaneRay r = ref rays[lane];
                if (!r.Active) continue;
                if (!Control(ref r, in controller, error[lane], out double taken, out double nextStep)) { h[lane] = r.Trial; continue; }
                RayState4 next = stepper.Y1.Get(lane, r.Y.ConstraintDrift);
                var done = new LaneStepDone(taken, nextStep, new Double3(segment.Q3X[lane], segment.Q3Y[lane], segment.Q3Z[lane]), segment.Polyline[lane],
                    segment.Radius[lane], violation[lane], radius[lane]);
                if (Continue(ref r, ref integrator, ref stepper, ref feed, lane, next, in done, horizon, out bool projected))
                {
                    y.Set(lane, in r.Y);
                    h[lane] = r.Trial;
                    ax[lane] = r.A.X; ay[lane] = r.A.Y; az[lane] = r.A.Z;
                    if (projected) r.NeedsSlope = true;
                    else k1.Set(lane, stepper.K7.Get(lane, 0));
                    continue;
                }
                feed.Finished(lane, in r.Result);
                if (!Refill(lane, ref r, ref feed, ref y, ref h)) active--;
                else { ax[lane] = r.A.X; ay[lane] = r.A.Y; az[lane] = r.A.Z; }
            }
        }
    }

    /// <summary>
    /// Starts the feed's next ray in <paramref name="lane"/> (rays that end before their first step are finished here);
    /// false, lane inactive, when the feed is empty.
    /// </summary>
    private bool Refill<T, TFeed>(int lane, ref LaneRay r, ref TFeed feed, ref RayLanes<T> y, ref T h)
        where T : struct, IDoubleLanes<T> where TFeed : struct, IGeodesicRayFeed
    {
        while (feed.TryNext(lane, out RayState3 start))
        {
            if (Begin(ref r, in start))
            {
                y.Set(lane, in r.Y);
                h[lane] = r.Trial;
                return true;
            }
            feed.Finished(lane, in r.Result);
        }
        r.Active = false;
        return false;
    }

    /// <summary><see cref="AdvanceScene{TSink, TStarts}(RayState3, ref TSink, ref TStarts)"/>'s launch and <see cref="Run{TSink, TStarts}"/>'s prologue; false when the ray ended already.</summary>
    private bool Begin(ref LaneRay r, in RayState3 start)
    {
        RayState4 s;
        double observerFrequency = double.NaN;
        if (!_launch.Enabled) s = LaunchFromScene(in start);
        else
        {
            ObserverTetrad tetrad = start.Position.Equals(_launch.Origin) ? _cameraTetrad : TetradAt(start.Position);
            s = LaunchThrough(in tetrad, start.Direction, out observerFrequency);
        }
        r = default;
        r.Y = s;
        r.StartTime = s.X[0];
        r.Traveled = start.PathLength;
        _metric.Metric(in s.X, out Metric4 g0);
        double infinityFrequency = g0.Apply(in s.K)[0];
        if (double.IsNaN(observerFrequency)) observerFrequency = infinityFrequency;
        r.ObserverFrequency = observerFrequency;
        r.Result.InfinityFrequencyRatio = observerFrequency / infinityFrequency;
        r.Result.DiskFrequencyRatio = double.NaN;
        r.A = _metric.ToScene(in s.X, out r.Side);
        r.ARadius = r.A.Length();
        r.H = _settings.InitialStep;
        if (_settings.MaxStepFractionOfRadius > 0)
        {
            r.Speed = SceneSpeed(in s);
            if (r.Speed > 0) r.H = Math.Min(_settings.MaxStep, Math.Max(r.H, InitialStepFractionOfRadius * Math.Max(r.ARadius, 1) / r.Speed));
        }
        TerminationCode code;
        if (!s.IsFinite()) code = TerminationCode.NumericalFailure;
        else if (_metric.IsInsideHorizon(in s.X, _settings.HorizonMargin)) code = TerminationCode.Horizon;
        else
        {
            r.Active = true;
            r.NeedsSlope = true;
            BeginStep(ref r);
            return true;
        }
        Finish(ref r.Result, code, 0, 0, 0, r.A, ref r.Y, r.Traveled, r.Side, 0);
        return false;
    }

    /// <summary>The loop's step-size preparation (radius cap) and <see cref="AdaptiveStepController.Advance"/>'s first trial.</summary>
    private void BeginStep(ref LaneRay r)
    {
        if (_settings.MaxStepFractionOfRadius > 0 && r.Speed > 0)
            r.H = Math.Min(r.H, Math.Max(_settings.MinStep, _settings.MaxStepFractionOfRadius * Math.Max(r.ARadius, 1) / r.Speed));
        r.Trial = Clamp(r.H);
        r.Rejections = 0;
        r.Forced = false;
    }

    private double Clamp(double h) => h >= _settings.MaxStep ? _settings.MaxStep : h >= _settings.MinStep ? h : _settings.MinStep;

    /// <summary>
    /// <see cref="AdaptiveStepController.Advance"/>'s decision on one attempt of error <paramref name="error"/>: true when the
    /// step is taken (its size and the next proposal out), false when the lane retries at <see cref="LaneRay.Trial"/>.
    /// </summary>
    private bool Control(ref LaneRay r, in AdaptiveStepController c, double error, out double taken, out double nextStep)
    {
        taken = r.Trial;
        nextStep = c.MinStep;
        if (r.Forced) return true;
        if (error <= 1.0)
        {
            double grow = error == 0.0 ? c.MaxFactor : Math.Min(c.MaxFactor, Math.Max(c.MinFactor, c.Safety * Math.Pow(error, Exponent)));
            if (r.Rejections > 0) grow = Math.Min(grow, 1.0);
            nextStep = Clamp(r.Trial * grow);
            return true;
        }
        r.Rejections++;
        r.Rejected++;
        if (r.Trial <= c.MinStep || r.Rejections > c.MaxRejectionsPerStep)
        {
            if (!(r.Trial > c.MinStep)) return true;
            r.Trial = c.MinStep;
            r.Forced = true;
            return false;
        }
        double shrink = c.Safety * Math.Pow(error, Exponent);
        if (!(shrink >= c.MinFactor)) shrink = c.MinFactor;
        r.Trial = Math.Max(r.Trial * Math.Min(shrink, 1.0), c.MinStep);
        return false;
    }

    /// <summary>Hands the lane's step to the scalar integrator (for the disk search); always true.</summary>
    private static bool Adopted<T>(ref TIntegrator integrator, ref GeodesicLaneStepper<T> stepper, int lane, double drift) where T : struct, IDoubleLanes<T>
    {
        stepper.AdoptLane(lane, drift, ref Unsafe.As<TIntegrator, DormandPrince5<RayState4>>(ref integrator));
        return true;
    }

    /// <summary>The controller's exponent −1/(order + 1) for DOPRI5.</summary>
    private const double Exponent = -1.0 / (5 + 1);

    /// <summary>
    /// <see cref="Run{TSink, TStarts}"/>'s loop body after an accepted step to <paramref name="next"/>: true when the ray goes on
    /// (its next trial prepared; <paramref name="projected"/> when the state was null-projected, so its slope is new),
    /// false when it ended (result finished).
    /// </summary>
    private bool Continue<T, TFeed>(ref LaneRay r, ref TIntegrator integrator, ref GeodesicLaneStepper<T> stepper, ref TFeed feed, int lane, RayState4 next,
        in LaneStepDone done, double horizon, out bool projected) where T : struct, IDoubleLanes<T> where TFeed : struct, IGeodesicRayFeed
    {
        projected = false;
        double taken = done.Taken, nextStep = done.NextStep;
        r.Steps++;
        r.H = nextStep;
        TerminationCode code;
        if (!next.IsFinite()) { code = TerminationCode.NumericalFailure; goto end; }
        double startTraveled = r.Traveled;
        int startSide = r.Side;
        // Only a step that changes the side of the disk plane needs the lane's dense output in scalar form (DiskCrossing's own first test).
        if (_disk.Enabled && ((r.A.Z > 0 && next.X[3] <= 0) || (r.A.Z < 0 && next.X[3] >= 0))
            && Adopted(ref integrator, ref stepper, lane, r.Y.ConstraintDrift)
            && DiskCrossing(ref integrator, r.A, in next, out double theta, out RayState4 at, out double radius))
        {
            RaySeg last = SampleSegment(ref integrator, in at, theta, r.A, r.Traveled, out _, out r.Side);
            r.Segments++;
            feed.SegmentStart(lane, new GeodesicSegmentStart(in r.Y, startTraveled, theta * taken), r.Steps);
            r.Traveled = last.TraveledB;
            r.Y = at;
            r.A = last.B;
            if (!feed.Accept(lane, Placed(in last, startSide))) { code = TerminationCode.Stopped; goto end; }
            code = TerminationCode.Hit;
            RecordDiskHit(ref r.Result, in at, radius, at.X[0] - r.StartTime, r.ObserverFrequency);
            goto end;
        }
        // SampleSegment of the whole step, computed in lanes (GeodesicLaneStepper.Segment), and NullDrift (KerrSchildLaneField.NullViolation).
        var segment = new RaySeg(r.A, _metric.ToScene(in next.X, out r.Side), r.Traveled + done.Polyline, done.Radius);
        Double3 beforeEnd = done.BeforeEnd;
        r.Traveled = segment.TraveledB;
        if (taken > 0) r.Speed = (r.Traveled - startTraveled) / taken;
        double violation = done.Violation;
        r.Drift = Math.Max(r.Drift, violation);
        if (!(violation <= BlownUpNullViolation)) { code = TerminationCode.NumericalFailure; goto end; }
        if (_settings.ProjectEverySteps > 0 && r.Steps % _settings.ProjectEverySteps == 0)
        {
            new NullProjector().Project(in _metric, ref next);
            projected = true;
        }
        RayState4 segmentStart = r.Y;
        r.Y = next;
        double radiusB = segment.B.Length(); // |a| of the next step: the loop's r1, escape radius and radius cap read it
        if (_settings.MaxStepFractionOfRadius > 0)
        {
            double r0 = Math.Max(r.ARadius, 1), r1 = Math.Max(radiusB, 1);
            if (r1 < r0) { double q = r1 / r0; r.H = Math.Max(_settings.MinStep, r.H * q * Math.Sqrt(Math.Sqrt(q))); }
        }
        r.A = segment.B;
        r.ARadius = radiusB;
        if (!double.IsFinite(segment.RadiusBound)) { code = TerminationCode.NumericalFailure; goto end; }
        r.Segments++;
        feed.SegmentStart(lane, new GeodesicSegmentStart(in segmentStart, startTraveled, taken), r.Steps);
        if (!feed.Accept(lane, Placed(in segment, startSide))) { code = TerminationCode.Stopped; goto end; }
        // IsInsideHorizon of the state, whose position the null projection leaves alone: the radius came from the lanes.
        if (done.EndRadius <= horizon) { code = TerminationCode.Horizon; goto end; }
        if (radiusB >= _settings.EscapeRadius && radiusB > beforeEnd.Length()) { code = TerminationCode.Escaped; goto end; }
        if (r.Steps < _settings.MaxSteps) { BeginStep(ref r); return true; }
        code = TerminationCode.MaxSteps;
    end:
        Finish(ref r.Result, code, r.Steps, r.Segments, r.Rejected, r.A, ref r.Y, r.Traveled, r.Side, r.Drift);
        return false;
    }
}
