using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// Re-integration of one stretch of a ray for curved-hit refinement: from a recorded segment start state, over a
/// given arc length, with fixed σ-steps of at most min(piece length, step length) arc length each (the same field
/// and integrator as the frame), emitting a RaySeg per piece with its own envelope bound.
/// </summary>
internal static class GrinRetrace
{
    /// <summary>Steps per piece at most; a piece needing more is emitted early (shorter, still bounded).</summary>
    private const int MaxStepsPerPiece = 64;

    public static TransportResult Run<TField, TIntegrator, TSink, TVolumes>(in TField field, ref TIntegrator integrator, RayState3 from,
        double arcLength, double maxPieceLength, in TransportSettings settings, in TVolumes volumes, ref TSink sink)
        where TField : struct, IRefractiveIndexField
        where TIntegrator : struct, IIntegrator<GrinState>
        where TSink : struct, ISegmentSink, ISegmentStartSink<RayState3>
        where TVolumes : struct, IFieldVolumes
    {
        var result = new TransportResult();
        double n = field.IndexAt(from.Position, out Double3 g);
        if (!(n > 0) || !double.IsFinite(n) || !(arcLength > 0))
            return Finish(ref result, TerminationCode.NumericalFailure, from);
        var system = new GrinRaySystem<TField>(field);
        var y = new GrinState(from.Position, from.Direction.Normalized() * n, from.PathLength);
        double end = from.PathLength + arcLength;
        double piece = Math.Min(maxPieceLength, arcLength);
        double h = Math.Min(piece, settings.StepLength);
        // The last piece ends where the integration reaches the arc length; a hair of slack avoids a sliver step.
        double stopSlack = 1e-12 * (1 + Math.Abs(end));
        integrator.Reset();
        while (y.S < end - stopSlack)
        {
            Double3 a = y.X;
            double pieceStart = y.S, pieceEnd = Math.Min(end, pieceStart + piece), k = g.Length() / n;
            var pieceStartState = new RayState3 { Position = y.X, Direction = y.P.Normalized(), PathLength = y.S };
            for (int step = 0; step < MaxStepsPerPiece && y.S < pieceEnd - stopSlack; step++)
            {
                double pLen = y.P.Length();
                double hs = Math.Min(h, pieceEnd - y.S) / pLen;
                GrinState next = integrator.Step(ref system, in y, hs, settings.Tolerance, settings.Tolerance, out _);
                if (!next.IsFinite()) return Finish(ref result, TerminationCode.NumericalFailure, from);
                y = next;
                result.Steps++;
                n = field.IndexAt(y.X, out g);
                if (!(n > 0)) return Finish(ref result, TerminationCode.NumericalFailure, from);
                if (settings.ConstraintProjection) { double pn = y.P.Length(); if (pn > 0) y.P *= n / pn; }
                k = Math.Max(k, g.Length() / n);
            }
            sink.SegmentStart(in pieceStartState, result.Steps);
            if (!GrinTransport.FlushSegment(ref sink, ref result, a, y, pieceStart, k, in volumes))
                return Finish(ref result, TerminationCode.Stopped, new RayState3 { Position = y.X, Direction = y.P.Normalized(), PathLength = y.S });
        }
        return Finish(ref result, TerminationCode.Escaped, new RayState3 { Position = y.X, Direction = y.P.Normalized(), PathLength = y.S });
    }

    private static TransportResult Finish(ref TransportResult result, TerminationCode code, RayState3 final)
    {
        result.Termination = code;
        result.Final = final;
        return result;
    }
}
