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

/// <summary>What a step emits: its segment in the scene (five dense-output samples, the certified RadiusBound), and re-integration of a segment for curved-hit refinement.</summary>
public readonly partial struct GeodesicTransport<TMetric, TIntegrator>
    where TMetric : struct, IMetricField
    where TIntegrator : struct, IIntegrator<RayState4>
{
    /// <summary>
    /// The segment over θ ∈ [0, <paramref name="theta"/>] of the last step, sampled at five points of the dense
    /// output; its RadiusBound is <see cref="GeodesicEnvelope"/>'s, its length the samples' polyline. Cartesian charts
    /// with a dense output of the method's own order need only the scene points (the renderer's default: no sampled
    /// state is kept, which measured 3 % of the step time); the others keep the states for the chart path.
    /// </summary>
    private RaySeg SampleSegment(ref TIntegrator integrator, in RayState4 end, double theta, Double3 a, double traveled,
        out Double3 beforeEnd, out int side)
    {
        Double3 b = _metric.ToScene(in end.X, out side);
        if (_metric.Chart == MetricChart.Cartesian && integrator.HasDenseOutput)
        {
            Double3 q1 = _metric.ToScene(integrator.Interpolate(0.25 * theta).X, out _);
            Double3 q2 = _metric.ToScene(integrator.Interpolate(0.5 * theta).X, out _);
            Double3 q3 = _metric.ToScene(integrator.Interpolate(0.75 * theta).X, out _);
            double polyline = (q1 - a).Length() + (q2 - q1).Length() + (q3 - q2).Length() + (b - q3).Length();
            beforeEnd = q3;
            return new RaySeg(a, b, traveled + polyline,
                GeodesicEnvelope.CartesianRadius(ref integrator, a, q1, q2, q3, b, theta, _settings.Tolerance, polyline));
        }
        RayState4 s1 = integrator.Interpolate(0.25 * theta), s2 = integrator.Interpolate(0.5 * theta), s3 = integrator.Interpolate(0.75 * theta);
        Double3 p1 = _metric.ToScene(in s1.X, out _), p2 = _metric.ToScene(in s2.X, out _), p3 = _metric.ToScene(in s3.X, out _);
        var samples = new SegmentSamples(in s1, in s2, in s3, in end, a, p1, p2, p3, b, theta);
        double length = samples.PolylineLength();
        double radius = GeodesicEnvelope.Radius(in _metric, ref integrator, in samples, _settings.Tolerance, length);
        beforeEnd = p3;
        return new RaySeg(a, b, traveled + length, radius);
    }

    /// <summary>A segment of the metric's own frame, placed in the scene, in the universe of the side it starts on.</summary>
    private RaySeg Placed(in RaySeg local, int startSide) =>
        new(_placement.PointToScene(local.A), _placement.PointToScene(local.B), local.TraveledB, local.RadiusBound, UniverseOf(startSide));

    /// <summary>Unit scene direction of motion.</summary>
    private Double3 SceneDirection(in RayState4 s)
    {
        Double3 d = SceneDifference(in s, out _);
        double len = d.Length();
        return len > 0 ? d / len : default;
    }

    /// <summary>
    /// Central difference of the embedding along k: ToScene(x + εk) − ToScene(x − εk), with ε scaled to the state
    /// (zero, and ε = 0, when k has no spatial part).
    /// </summary>
    private Double3 SceneDifference(in RayState4 s, out double eps)
    {
        double kNorm = Math.Abs(s.K[1]) + Math.Abs(s.K[2]) + Math.Abs(s.K[3]);
        eps = 0;
        if (!(kNorm > 0)) return default;
        eps = 1e-6 * (1 + Math.Abs(s.X[1]) + Math.Abs(s.X[2]) + Math.Abs(s.X[3])) / kNorm;
        return _metric.ToScene(Vector4d.AddScaled(in s.X, in s.K, eps), out _) - _metric.ToScene(Vector4d.AddScaled(in s.X, in s.K, -eps), out _);
    }

    /// <summary>
    /// Re-integrates one segment from its start: the segment's affine length in equal pieces of one integrator step
    /// each (shorter than the accepted step, so at least as accurate), each emitted with its own bound and start state.
    /// </summary>
    public TransportResult Retrace<TSink>(in GeodesicSegmentStart from, double arcLength, double maxPieceLength, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
    {
        var result = new TransportResult();
        int pieces = maxPieceLength > 0 && arcLength > maxPieceLength
            ? (int)Math.Min(MaxRetracePieces, Math.Ceiling(arcLength / maxPieceLength * (1 - 1e-12))) : 1;
        double dl = from.LambdaSpan / pieces;
        TIntegrator integrator = default;
        var system = new GeodesicSystem<TMetric>(_metric);
        RayState4 y = from.State;
        Double3 a = _metric.ToScene(in y.X, out int side);
        double traveled = from.PathLength;
        TerminationCode code = TerminationCode.Escaped;
        for (int i = 0; i < pieces; i++)
        {
            RayState4 next = integrator.Step(ref system, in y, dl, _settings.Tolerance, _settings.Tolerance, out _);
            result.Steps++;
            if (!next.IsFinite()) { code = TerminationCode.NumericalFailure; break; }
            RaySeg piece = SampleSegment(ref integrator, in next, 1, a, traveled, out _, out int endSide);
            result.Segments++;
            sink.SegmentStart(new GeodesicSegmentStart(in y, traveled, dl), result.Steps);
            bool go = sink.Accept(Placed(in piece, side));
            y = next; a = piece.B; traveled = piece.TraveledB; side = endSide;
            if (!go) { code = TerminationCode.Stopped; break; }
        }
        result.Termination = code;
        result.Final = new RayState3(_placement.PointToScene(a), _placement.VectorToScene(SceneDirection(in y)), traveled);
        result.Universe = UniverseOf(side);
        return result;
    }

    /// <summary>Retrace splits a segment into at most this many pieces (the refiner asks for ≤ 8).</summary>
    private const int MaxRetracePieces = 64;
}
