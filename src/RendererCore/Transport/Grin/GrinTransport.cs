using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Optics;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// Tier-0 transport: integrates the ray equation through a refractive-index field and emits RaySeg chains
/// into a sink as it goes. Static and generic over struct field, integrator and sink, so each combination
/// is specialised by the JIT with no allocation or dispatch per step. Where n jumps (a field's edge, docs/GEOMETRY.md
/// "Index jumps") the step is cut at the surface, located on the curved path to
/// <see cref="GrinInterfaces.LocateTolerance"/>, and the ray refracts by Snell's law (carrying the Fresnel weight T) or
/// reflects totally; the interface ends a segment, so each segment's RadiusBound covers a smooth path.
/// </summary>
public static class GrinTransport
{
    /// <summary>How far past a field box's face a free-flying ray is placed so that it is inside.</summary>
    internal const double EntryNudge = 1e-9;

    public static TransportResult Advance<TField, TIntegrator, TSink, TVolumes>(in TField field, ref TIntegrator integrator,
        RayState3 start, in TransportSettings settings, in TVolumes volumes, ref TSink sink)
        where TField : struct, IIndexJumpField
        where TIntegrator : struct, IIntegrator<GrinState>
        where TSink : struct, ISegmentSink
        where TVolumes : struct, IFieldVolumes
    {
        NoSegmentStarts<RayState3> none = default;
        return Advance(in field, ref integrator, start, in settings, in volumes, ref sink, ref none);
    }

    /// <summary>As the plain overload, also reporting each segment's start state to <paramref name="starts"/> (curved-hit refinement).</summary>
    /// <remarks>
    /// Generic over where the fields and their volumes live (<typeparamref name="TField"/>, <typeparamref name="TVolumes"/>):
    /// the snapshot's arrays on the CPU, device buffers in the GPU backend's kernel, which compiles this same method.
    /// </remarks>
    public static TransportResult Advance<TField, TIntegrator, TSink, TStarts, TVolumes>(in TField field, ref TIntegrator integrator,
        RayState3 start, in TransportSettings settings, in TVolumes volumes, ref TSink sink, ref TStarts starts)
        where TField : struct, IIndexJumpField
        where TIntegrator : struct, IIntegrator<GrinState>
        where TSink : struct, ISegmentSink
        where TStarts : struct, ISegmentStartSink<RayState3>
        where TVolumes : struct, IFieldVolumes
    {
        var result = new TransportResult();
        Double3 x = start.Position, d = start.Direction;
        double s = start.PathLength;
        var system = new GrinRaySystem<TField>(field);
        bool adaptive = integrator.HasErrorEstimate;
        double hSigmaNext = 0;

        while (true)
        {
            if (!volumes.Contains(x))
            {
                // Vacuum: exact straight flight to the next field box, or out of the scene.
                double tEntry = volumes.EntryDistance(x, d);
                double tEscape = EscapeDistance(x, d, settings.EscapeRadius);
                bool escapes = !(tEntry < tEscape);
                double t = escapes ? tEscape : tEntry + EntryNudge * (1 + tEntry);
                Double3 xn = x + d * t;
                result.Steps++;
                starts.SegmentStart(new RayState3 { Position = x, Direction = d, PathLength = s, InterfaceLoss = result.InterfaceLoss }, result.Steps);
                // The straight flight is exact, so a jump surface at the field's face is crossed where the chord crosses it.
                if (field.FirstJumpCrossing(x, xn, out int face, out double tc))
                {
                    Double3 xs = x + (xn - x) * tc;
                    InterfaceEvent e = GrinInterfaces.Cross(in field, face, xs, x, d, out Double3 xOut, out Double3 dOut, out double w, out _);
                    if (e != InterfaceEvent.None)
                    {
                        if (!Emit(ref sink, ref result, new RaySeg(x, xs, s + t * tc, 0) { EndEvent = e }))
                            return Finish(ref result, TerminationCode.Stopped, xs, d, s + t * tc);
                        Record(ref result, w);
                        x = xOut; d = dOut; s += t * tc; hSigmaNext = 0;
                        if (result.Steps >= settings.MaxSteps) return Finish(ref result, TerminationCode.MaxSteps, x, d, s);
                        continue;
                    }
                }
                if (!Emit(ref sink, ref result, new RaySeg(x, xn, s + t, 0)))
                    return Finish(ref result, TerminationCode.Stopped, xn, d, s + t);
                x = xn; s += t;
                if (escapes) return Finish(ref result, TerminationCode.Escaped, x, d, s);
                if (result.Steps >= settings.MaxSteps) return Finish(ref result, TerminationCode.MaxSteps, x, d, s);
                continue;
            }

            double n = field.IndexAt(x, out Double3 g);
            if (!(n > 0) || !double.IsFinite(n)) return Finish(ref result, TerminationCode.NumericalFailure, x, d, s);
            var y = new GrinState(x, d * n, s);
            integrator.Reset();
            Double3 segA = x, segD = d;
            double segS = s, segK = g.Length() / n;
            int stepsInSeg = 0;
            if (hSigmaNext <= 0) hSigmaNext = settings.StepLength / n;
            // σ-step bounds from the index at entry: Δs = |p|·Δσ stays within [min, max]·(n_max/n_entry). The settings were
            // validated when the scene was read (0 < min ≤ max, tolerance > 0), so the controller skips its checks (and throws).
            var controller = adaptive
                ? AdaptiveStepController.Prevalidated(settings.MinStepLength / n, settings.MaxStepLength / n, settings.Tolerance, settings.Tolerance)
                : default;

            while (true)
            {
                if (result.Steps >= settings.MaxSteps)
                {
                    starts.SegmentStart(new RayState3 { Position = segA, Direction = segD, PathLength = segS, InterfaceLoss = result.InterfaceLoss }, result.Steps);
                    FlushSegment(ref sink, ref result, segA, y, segS, segK, volumes);
                    return Finish(ref result, TerminationCode.MaxSteps, y.X, y.P.Normalized(), y.S);
                }
                GrinState next;
                double hTaken;
                if (adaptive)
                {
                    next = controller.Advance<GrinState, TIntegrator, GrinRaySystem<TField>>(ref integrator, ref system, in y,
                        hSigmaNext, out AdaptiveStepReport report);
                    hSigmaNext = report.NextStep;
                    hTaken = report.StepTaken;
                    result.RejectedSteps += report.Rejections;
                }
                else
                {
                    double pLen = y.P.Length();
                    Double3 t = y.P / pLen;
                    double kappa = (g - Double3.Dot(g, t) * t).Length() / n;
                    hTaken = StepPolicy.ComputeStep(settings.StepLength, settings.MinStepLength, settings.MaxStepLength,
                        settings.StepAdaptGain, settings.LowCurvatureBoost, kappa) / pLen;
                    next = integrator.Step(ref system, in y, hTaken, settings.Tolerance, settings.Tolerance, out _);
                }
                if (!next.IsFinite()) return Finish(ref result, TerminationCode.NumericalFailure, y.X, y.P.Normalized(), y.S);
                if (field.FirstJumpCrossing(y.X, next.X, out int surface, out double chordT))
                {
                    GrinState at = GrinInterfaces.Locate(in field, ref integrator, ref system, in y, in next, hTaken, surface, chordT, settings.Tolerance);
                    InterfaceEvent e = GrinInterfaces.Cross(in field, surface, at.X, y.X, at.P.Normalized(),
                        out Double3 xOut, out Double3 dOut, out double w, out _);
                    if (e != InterfaceEvent.None && at.IsFinite())
                    {
                        result.Steps++;
                        starts.SegmentStart(new RayState3 { Position = segA, Direction = segD, PathLength = segS, InterfaceLoss = result.InterfaceLoss }, result.Steps);
                        if (!FlushSegment(ref sink, ref result, segA, at, segS, segK, volumes, e))
                            return Finish(ref result, TerminationCode.Stopped, at.X, at.P.Normalized(), at.S);
                        Record(ref result, w);
                        x = xOut; d = dOut; s = at.S; hSigmaNext = 0;
                        if (result.Steps >= settings.MaxSteps) return Finish(ref result, TerminationCode.MaxSteps, x, d, s);
                        break;
                    }
                    // No jump after all (overlapping fields cancel there): retake the step so the integrator's memory
                    // (FSAL stage, dense output) is that of the step the ray goes on with.
                    next = integrator.Step(ref system, in y, hTaken, settings.Tolerance, settings.Tolerance, out _);
                }
                y = next;
                result.Steps++;
                stepsInSeg++;
                n = field.IndexAt(y.X, out g);
                if (!(n > 0)) return Finish(ref result, TerminationCode.NumericalFailure, y.X, y.P.Normalized(), y.S);
                // The σ-form keeps H = (|p|² − n²)/2 = 0 only up to integration error: track it, optionally project.
                double pNorm = y.P.Length();
                result.MaxConstraintDrift = Math.Max(result.MaxConstraintDrift, Math.Abs(pNorm - n) / n);
                if (settings.ConstraintProjection && pNorm > 0) y.P *= n / pNorm;
                segK = Math.Max(segK, g.Length() / n);

                bool leaving = !volumes.Contains(y.X);
                // Beyond the escape sphere and moving away from it: a ray launched (or bent) inward out there is not lost.
                bool escaped = y.X.LengthSquared() > settings.EscapeRadius * settings.EscapeRadius && Double3.Dot(y.X, y.P) > 0;
                if (stepsInSeg >= settings.CollisionEveryNSteps || leaving || escaped)
                {
                    starts.SegmentStart(new RayState3 { Position = segA, Direction = segD, PathLength = segS, InterfaceLoss = result.InterfaceLoss }, result.Steps);
                    if (!FlushSegment(ref sink, ref result, segA, y, segS, segK, volumes))
                        return Finish(ref result, TerminationCode.Stopped, y.X, y.P.Normalized(), y.S);
                    segA = y.X; segD = y.P.Normalized(); segS = y.S; segK = g.Length() / n; stepsInSeg = 0;
                }
                if (escaped) return Finish(ref result, TerminationCode.Escaped, y.X, y.P.Normalized(), y.S);
                if (leaving) { x = y.X; d = y.P.Normalized(); s = y.S; break; }
            }
        }
    }

    internal static bool FlushSegment<TSink, TVolumes>(ref TSink sink, ref TransportResult result, Double3 a, in GrinState y,
        double segS, double segK, in TVolumes volumes, InterfaceEvent endEvent = InterfaceEvent.None)
        where TSink : struct, ISegmentSink where TVolumes : struct, IFieldVolumes
    {
        double length = y.S - segS;
        if (length <= 0 && endEvent == InterfaceEvent.None) return true;
        double radius = EnvelopeBound.Radius(a, y.X, Math.Max(0, length), segK, in volumes, out bool capped);
        if (capped) result.CappedRadiusBounds++;
        return Emit(ref sink, ref result, new RaySeg(a, y.X, y.S, radius) { EndEvent = endEvent });
    }

    /// <summary>Counts an interface event and multiplies the followed branch's power weight by <paramref name="weight"/>.</summary>
    internal static void Record(ref TransportResult result, double weight)
    {
        result.InterfaceEvents++;
        result.InterfaceLoss = 1 - (1 - result.InterfaceLoss) * weight;
    }

    private static bool Emit<TSink>(ref TSink sink, ref TransportResult result, in RaySeg seg) where TSink : struct, ISegmentSink
    {
        result.Segments++;
        return sink.Accept(in seg);
    }

    internal static TransportResult Finish(ref TransportResult result, TerminationCode code, Double3 x, Double3 d, double s)
    {
        result.Termination = code;
        result.Final = new RayState3(x, d, s);
        return result;
    }

    /// <summary>Distance along d to the escape sphere |x| = R (ahead); R itself if the ray is already outside and leaving.</summary>
    internal static double EscapeDistance(Double3 x, Double3 d, double radius)
    {
        double b = Double3.Dot(x, d), c = x.LengthSquared() - radius * radius;
        double disc = b * b - c;
        if (disc < 0) return radius;
        double t = -b + Math.Sqrt(disc);
        return t > 0 ? t : radius;
    }
}
