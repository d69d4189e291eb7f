using System;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Optics;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// Several GRIN rays per SIMD register: <see cref="GrinTransport"/>'s loop for one ray per lane, the Dormand–Prince stages
/// of all lanes in one <see cref="GrinLaneStepper{T}"/> step over <see cref="FieldLanes"/>, each lane with its own σ-step,
/// accept or reject and end; a lane whose ray has ended takes the feed's next ray. Each ray gets the bits the scalar
/// transport gives it: the lane arithmetic is the scalar operation sequence, and everything else (vacuum flight, index
/// jumps and their location, segments and their RadiusBound, step control) is the scalar code run per lane. CPU only:
/// GPU kernels compile the scalar <see cref="GrinTransport"/>.
/// </summary>
public readonly struct GrinLaneTransport
{
    private readonly FieldSystem _field;
    private readonly FieldLanes _lanes;
    private readonly TransportSettings _settings;
    private readonly FieldVolumes _volumes;

    private GrinLaneTransport(FieldSystem field, FieldLanes lanes, TransportSettings settings, FieldVolumes volumes)
    {
        _field = field; _lanes = lanes; _settings = settings; _volumes = volumes;
    }

    /// <summary>Whether this CPU runs the lanes as vector registers (512- or 256-bit); otherwise <see cref="Advance{TFeed}"/> runs one ray at a time.</summary>
    public static bool HardwareAccelerated => Vector512.IsHardwareAccelerated || Vector256.IsHardwareAccelerated;

    /// <summary>The lane width <see cref="Advance{TFeed}"/> uses here: 8 (AVX-512), 4 (AVX2) or 1.</summary>
    public static int Width => Vector512.IsHardwareAccelerated ? 8 : Vector256.IsHardwareAccelerated ? 4 : 1;

    /// <summary>
    /// The lane form of <paramref name="transport"/>: the analytic-field (<see cref="FieldSystem"/>) DOPRI5 GRIN transport
    /// whose fields <see cref="FieldLanes"/> takes. False, with <paramref name="reason"/>, for any other.
    /// </summary>
    public static bool TryCreate<TTransport>(in TTransport transport, out GrinLaneTransport lanes, out string reason) where TTransport : struct
    {
        lanes = default;
        if (typeof(TTransport) != typeof(GrinRayTransport<FieldSystem, DormandPrince5<GrinState>>))
        {
            reason = $"{typeof(TTransport).Name} is not the analytic-field DOPRI5 GRIN transport";
            return false;
        }
        ref readonly var grin = ref Unsafe.As<TTransport, GrinRayTransport<FieldSystem, DormandPrince5<GrinState>>>(ref Unsafe.AsRef(in transport));
        FieldSystem field = grin.Field;
        if (!FieldLanes.TryCreate(in field, out FieldLanes fieldLanes, out reason)) return false;
        lanes = new GrinLaneTransport(field, fieldLanes, grin.Settings, grin.Volumes);
        return true;
    }

    /// <summary>Every ray of <paramref name="feed"/>, <see cref="Width"/> at a time.</summary>
    public void Advance<TFeed>(ref TFeed feed) where TFeed : struct, IGrinRayFeed
    {
        if (Vector512.IsHardwareAccelerated) Advance<Lanes512, TFeed>(ref feed);
        else if (Vector256.IsHardwareAccelerated) Advance<Lanes256, TFeed>(ref feed);
        else Advance<ScalarLanes, TFeed>(ref feed);
    }

    /// <summary><see cref="Advance{TFeed}"/> with lanes of type <typeparamref name="T"/> (tests pick the width; <see cref="ScalarLanes"/> runs one lane).</summary>
    public void Advance<T, TFeed>(ref TFeed feed) where T : struct, IDoubleLanes<T> where TFeed : struct, IGrinRayFeed
    {
        int n = T.Count;
        GrinLaneRays rays = default;
        GrinLaneStepper<T> stepper = default;
        GrinStateLanes<T> y = default, k1 = default;
        T h = T.Broadcast(1);
        var system = new GrinRaySystem<FieldSystem>(_field);
        // The controller's factors (safety, growth and shrink limits, retries); the σ-step bounds are each lane's own.
        var factors = AdaptiveStepController.Prevalidated(1, 1, _settings.Tolerance, _settings.Tolerance);
        int active = 0;
        for (int lane = 0; lane < n; lane++)
            if (Refill(lane, ref rays[lane], ref feed, ref y, ref h)) active++;
        while (active > 0)
        {
            // A state new to the lane (a ray entering a medium, a projected momentum) needs f(y): the scalar system's, which is
            // the lane form's bit for bit and costs one lane's share.
            for (int lane = 0; lane < n; lane++)
                if (rays[lane].Active && rays[lane].NeedsSlope) { k1.Set(lane, system.Derivative(in rays[lane].Y)); rays[lane].NeedsSlope = false; }
            stepper.Step(in _lanes, in y, in k1, h, _settings.Tolerance, _settings.Tolerance, out T error);
            T mayCross = _lanes.MayCrossJump(y.X, y.Y, y.Z, stepper.Y1.X, stepper.Y1.Y, stepper.Y1.Z);
            for (int lane = 0; lane < n; lane++)
            {
                ref GrinLaneRay r = ref rays[lane];
                if (!r.Active) continue;
                if (!Control(ref r, in factors, error[lane], out double taken, out double nextStep)) { h[lane] = r.Trial; continue; }
                var g1 = new Double3(stepper.Gx1[lane], stepper.Gy1[lane], stepper.Gz1[lane]);
                bool jumpTest = BitConverter.DoubleToInt64Bits(mayCross[lane]) != 0;
                Outcome o = AfterStep(ref r, ref system, ref feed, lane, stepper.Y1.Get(lane), taken, nextStep, stepper.N1[lane], g1, jumpTest);
                if (o == Outcome.Stepping)
                {
                    y.Set(lane, in r.Y);
                    h[lane] = r.Trial;
                    if (!r.NeedsSlope) k1.Set(lane, stepper.K7.Get(lane));
                    continue;
                }
                if (o == Outcome.Outside && Enter(ref r, ref feed, lane))
                {
                    y.Set(lane, in r.Y);
                    h[lane] = r.Trial;
                    continue;
                }
                feed.Finished(lane, in r.Result);
                if (!Refill(lane, ref r, ref feed, ref y, ref h)) active--;
            }
        }
    }

    /// <summary>Where a lane's ray stands after a step: still in the medium, back in the outer loop (left it, or met an index jump), or ended.</summary>
    private enum Outcome : byte { Stepping, Outside, Ended }

    /// <summary>Starts the feed's next rays in <paramref name="lane"/> until one enters a medium (the others end here); false, lane inactive, when the feed is empty.</summary>
    private bool Refill<T, TFeed>(int lane, ref GrinLaneRay r, ref TFeed feed, ref GrinStateLanes<T> y, ref T h)
        where T : struct, IDoubleLanes<T> where TFeed : struct, IGrinRayFeed
    {
        while (feed.TryNext(lane, out RayState3 start))
        {
            r = default;
            r.X = start.Position; r.D = start.Direction; r.S = start.PathLength;
            if (Enter(ref r, ref feed, lane))
            {
                r.Active = true;
                y.Set(lane, in r.Y);
                h[lane] = r.Trial;
                return true;
            }
            feed.Finished(lane, in r.Result);
        }
        r.Active = false;
        return false;
    }

    /// <summary>
    /// The scalar loop's outer part from where the ray stands: straight flights through vacuum (with index jumps at field
    /// faces) until it is inside a medium, whose pass it prepares (true), or it ends (false, result finished).
    /// </summary>
    private bool Enter<TFeed>(ref GrinLaneRay r, ref TFeed feed, int lane) where TFeed : struct, IGrinRayFeed
    {
        ref TransportResult result = ref r.Result;
        while (true)
        {
            if (!_volumes.Contains(r.X))
            {
                Double3 x = r.X, d = r.D;
                double s = r.S;
                double tEntry = _volumes.EntryDistance(x, d);
                double tEscape = GrinTransport.EscapeDistance(x, d, _settings.EscapeRadius);
                bool escapes = !(tEntry < tEscape);
                double t = escapes ? tEscape : tEntry + GrinTransport.EntryNudge * (1 + tEntry);
                Double3 xn = x + d * t;
                result.Steps++;
                feed.SegmentStart(lane, new RayState3 { Position = x, Direction = d, PathLength = s, InterfaceLoss = result.InterfaceLoss }, result.Steps);
                if (_lanes.CanJump && _field.FirstJumpCrossing(x, xn, out int face, out double tc))
                {
                    Double3 xs = x + (xn - x) * tc;
                    InterfaceEvent e = GrinInterfaces.Cross(in _field, face, xs, x, d, out Double3 xOut, out Double3 dOut, out double w, out _);
                    if (e != InterfaceEvent.None)
                    {
                        if (!Emit(ref feed, lane, ref result, new RaySeg(x, xs, s + t * tc, 0) { EndEvent = e }))
                        { GrinTransport.Finish(ref result, TerminationCode.Stopped, xs, d, s + t * tc); return false; }
                        GrinTransport.Record(ref result, w);
                        r.X = xOut; r.D = dOut; r.S = s + t * tc; r.HNext = 0;
                        if (result.Steps >= _settings.MaxSteps) { GrinTransport.Finish(ref result, TerminationCode.MaxSteps, r.X, r.D, r.S); return false; }
                        continue;
                    }
                }
                if (!Emit(ref feed, lane, ref result, new RaySeg(x, xn, s + t, 0)))
                { GrinTransport.Finish(ref result, TerminationCode.Stopped, xn, d, s + t); return false; }
                r.X = xn; r.S = s + t;
                if (escapes) { GrinTransport.Finish(ref result, TerminationCode.Escaped, r.X, d, r.S); return false; }
                if (result.Steps >= _settings.MaxSteps) { GrinTransport.Finish(ref result, TerminationCode.MaxSteps, r.X, d, r.S); return false; }
                continue;
            }
            double n = _field.IndexAt(r.X, out Double3 g);
            if (!(n > 0) || !double.IsFinite(n)) { GrinTransport.Finish(ref result, TerminationCode.NumericalFailure, r.X, r.D, r.S); return false; }
            r.Y = new GrinState(r.X, r.D * n, r.S);
            r.SegA = r.X; r.SegD = r.D; r.SegS = r.S; r.SegK = g.Length() / n;
            r.StepsInSeg = 0;
            if (r.HNext <= 0) r.HNext = _settings.StepLength / n;
            r.MinStep = _settings.MinStepLength / n; r.MaxStep = _settings.MaxStepLength / n;
            r.NeedsSlope = true;
            return BeginStep(ref r, ref feed, lane);
        }
    }

    /// <summary>The inner loop's step-limit test and <see cref="AdaptiveStepController.Advance"/>'s first trial; false when the ray ended at the limit.</summary>
    private bool BeginStep<TFeed>(ref GrinLaneRay r, ref TFeed feed, int lane) where TFeed : struct, IGrinRayFeed
    {
        if (r.Result.Steps >= _settings.MaxSteps)
        {
            feed.SegmentStart(lane, SegmentStartOf(in r), r.Result.Steps);
            Flush(ref feed, lane, ref r, in r.Y);
            GrinTransport.Finish(ref r.Result, TerminationCode.MaxSteps, r.Y.X, r.Y.P.Normalized(), r.Y.S);
            return false;
        }
        r.Trial = Clamp(in r, r.HNext);
        r.Rejections = 0;
        r.Forced = false;
        return true;
    }

    private static double Clamp(in GrinLaneRay r, double h) => h >= r.MaxStep ? r.MaxStep : h >= r.MinStep ? h : r.MinStep;

    /// <summary>The controller's exponent −1/(order + 1) for DOPRI5.</summary>
    private const double Exponent = -1.0 / (5 + 1);

    /// <summary>
    /// <see cref="AdaptiveStepController.Advance"/>'s decision on one attempt of error <paramref name="error"/> with the lane's
    /// bounds: true when the step is taken (its size and the next proposal out), false when the lane retries at
    /// <see cref="GrinLaneRay.Trial"/> from the same state.
    /// </summary>
    private static bool Control(ref GrinLaneRay r, in AdaptiveStepController c, double error, out double taken, out double nextStep)
    {
        taken = r.Trial;
        nextStep = r.MinStep;
        if (r.Forced) { r.Result.RejectedSteps += r.Rejections; return true; }
        if (error <= 1.0)
        {
            double grow = error == 0.0 ? c.MaxFactor : Math.Min(c.MaxFactor, Math.Max(c.MinFactor, c.Safety * Math.Pow(error, Exponent)));
            if (r.Rejections > 0) grow = Math.Min(grow, 1.0);
            nextStep = Clamp(in r, r.Trial * grow);
            r.Result.RejectedSteps += r.Rejections;
            return true;
        }
        r.Rejections++;
        if (r.Trial <= r.MinStep || r.Rejections > c.MaxRejectionsPerStep)
        {
            if (!(r.Trial > r.MinStep)) { r.Result.RejectedSteps += r.Rejections; return true; }
            r.Trial = r.MinStep;
            r.Forced = true;
            return false;
        }
        double shrink = c.Safety * Math.Pow(error, Exponent);
        if (!(shrink >= c.MinFactor)) shrink = c.MinFactor;
        r.Trial = Math.Max(r.Trial * Math.Min(shrink, 1.0), r.MinStep);
        return false;
    }

    /// <summary>
    /// The scalar inner loop's body after an accepted step to <paramref name="next"/> (n and ∇n there from the lanes);
    /// <paramref name="jumpTest"/> false where the lanes found that the step's chord crosses no jump surface
    /// (<see cref="FieldLanes.MayCrossJump{T}"/>).
    /// </summary>
    private Outcome AfterStep<TFeed>(ref GrinLaneRay r, ref GrinRaySystem<FieldSystem> system, ref TFeed feed, int lane, GrinState next,
        double hTaken, double nextStep, double n, Double3 g, bool jumpTest) where TFeed : struct, IGrinRayFeed
    {
        ref TransportResult result = ref r.Result;
        r.HNext = nextStep;
        ref GrinState y = ref r.Y;
        if (!next.IsFinite()) return End(ref result, TerminationCode.NumericalFailure, y.X, y.P.Normalized(), y.S);
        if (jumpTest && _field.FirstJumpCrossing(y.X, next.X, out int surface, out double chordT))
        {
            // Locate retakes the step from y at fractions of it; a fresh integrator computes the same f(y) the scalar one reuses.
            DormandPrince5<GrinState> integrator = default;
            GrinState at = GrinInterfaces.Locate(in _field, ref integrator, ref system, in y, in next, hTaken, surface, chordT, _settings.Tolerance);
            InterfaceEvent e = GrinInterfaces.Cross(in _field, surface, at.X, y.X, at.P.Normalized(), out Double3 xOut, out Double3 dOut, out double w, out _);
            if (e != InterfaceEvent.None && at.IsFinite())
            {
                result.Steps++;
                feed.SegmentStart(lane, SegmentStartOf(in r), result.Steps);
                if (!Flush(ref feed, lane, ref r, in at, e)) return End(ref result, TerminationCode.Stopped, at.X, at.P.Normalized(), at.S);
                GrinTransport.Record(ref result, w);
                r.X = xOut; r.D = dOut; r.S = at.S; r.HNext = 0;
                if (result.Steps >= _settings.MaxSteps) return End(ref result, TerminationCode.MaxSteps, r.X, r.D, r.S);
                return Outcome.Outside;
            }
            // No jump after all: the scalar loop retakes the step from y with the same σ-step, which gives next's bits again.
        }
        y = next;
        result.Steps++;
        r.StepsInSeg++;
        if (!(n > 0)) return End(ref result, TerminationCode.NumericalFailure, y.X, y.P.Normalized(), y.S);
        double pNorm = y.P.Length();
        result.MaxConstraintDrift = Math.Max(result.MaxConstraintDrift, Math.Abs(pNorm - n) / n);
        if (_settings.ConstraintProjection && pNorm > 0)
        {
            Double3 p = y.P;
            y.P *= n / pNorm;
            // An unchanged momentum keeps f(y) (the scalar integrator's first-same-as-last reuse); a projected one needs it anew.
            r.NeedsSlope = !new GrinState(y.X, p, y.S).SameBits(in y);
        }
        r.SegK = Math.Max(r.SegK, g.Length() / n);
        bool leaving = !_volumes.Contains(y.X);
        bool escaped = y.X.LengthSquared() > _settings.EscapeRadius * _settings.EscapeRadius && Double3.Dot(y.X, y.P) > 0;
        if (r.StepsInSeg >= _settings.CollisionEveryNSteps || leaving || escaped)
        {
            feed.SegmentStart(lane, SegmentStartOf(in r), result.Steps);
            if (!Flush(ref feed, lane, ref r, in y)) return End(ref result, TerminationCode.Stopped, y.X, y.P.Normalized(), y.S);
            r.SegA = y.X; r.SegD = y.P.Normalized(); r.SegS = y.S; r.SegK = g.Length() / n; r.StepsInSeg = 0;
        }
        if (escaped) return End(ref result, TerminationCode.Escaped, y.X, y.P.Normalized(), y.S);
        if (leaving) { r.X = y.X; r.D = y.P.Normalized(); r.S = y.S; return Outcome.Outside; }
        return BeginStep(ref r, ref feed, lane) ? Outcome.Stepping : Outcome.Ended;
    }

    private static Outcome End(ref TransportResult result, TerminationCode code, Double3 x, Double3 d, double s)
    {
        GrinTransport.Finish(ref result, code, x, d, s);
        return Outcome.Ended;
    }

    private static RayState3 SegmentStartOf(in GrinLaneRay r) =>
        new() { Position = r.SegA, Direction = r.SegD, PathLength = r.SegS, InterfaceLoss = r.Result.InterfaceLoss };

    /// <summary><see cref="GrinTransport.FlushSegment{TSink, TVolumes}"/> into the lane's feed.</summary>
    private bool Flush<TFeed>(ref TFeed feed, int lane, ref GrinLaneRay r, in GrinState y, InterfaceEvent endEvent = InterfaceEvent.None)
        where TFeed : struct, IGrinRayFeed
    {
        double length = y.S - r.SegS;
        if (length <= 0 && endEvent == InterfaceEvent.None) return true;
        double radius = EnvelopeBound.Radius(r.SegA, y.X, Math.Max(0, length), r.SegK, in _volumes, out bool capped);
        if (capped) r.Result.CappedRadiusBounds++;
        return Emit(ref feed, lane, ref r.Result, new RaySeg(r.SegA, y.X, y.S, radius) { EndEvent = endEvent });
    }

    private static bool Emit<TFeed>(ref TFeed feed, int lane, ref TransportResult result, in RaySeg seg) where TFeed : struct, IGrinRayFeed
    {
        result.Segments++;
        return feed.Accept(lane, in seg);
    }
}
