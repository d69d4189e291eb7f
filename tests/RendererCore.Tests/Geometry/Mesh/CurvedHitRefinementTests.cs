using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Geometry.Mesh;

/// <summary>
/// Curved-segment intersection inside a strong lens (n from 2 at the centre to 1 at r = 1, curvature up to ~1.5, so a
/// segment of length 0.6 has a sagitta of several hundredths): refinement against the chord test and a dense reference.
/// </summary>
public class CurvedHitRefinementTests
{
    private static readonly FieldSourceDesc Lens = new()
    {
        // n = 1 + (1 − r)³: 2 at the centre, with n, ∇n and ∇²n continuous at the rim (a kink in ∇n there would cost
        // any fixed-step integrator its order, an integration error that is not the geometric test's).
        Path = "fields/lens", Shape = FieldShapeType.SphereRadial, Curve = FieldCurveType.Power, A = 1, B = 3, C = 0, Amplitude = 1,
        ROuter = 1,
    };

    // Long, strongly curved segments: 20 RK4 steps of 0.03 per RaySeg.
    private static readonly RenderSettingsDesc Coarse = new() { Integrator = XPrimeRay.RendererCore.Integrators.IntegratorKind.RK4, StepLength = 0.03, MaxStepLength = 0.03, CollisionEveryNSteps = 20, StepAdaptGain = 0, LowCurvatureBoost = 1 };
    // Dense reference: steps of 2e-4, one RaySeg per step (chord sagitta ≈ κh²/8 ≈ 1e-8).
    private static readonly RenderSettingsDesc Dense = Coarse with { StepLength = 2e-4, MaxStepLength = 2e-4, MinStepLength = 2e-4, CollisionEveryNSteps = 1, MaxSteps = 200000 };

    private static readonly RayState3 Ray = new(new Double3(-2, 0.45, 0), new Double3(1, 0, 0));

    private static SceneSnapshot Snapshot(RenderSettingsDesc render, params MeshInstanceDesc[] plates) => SnapshotBuilder.Build(new SceneDescription
    {
        Fields = [Lens], Render = render,
        Meshes = [new MeshDesc { Name = "plate", Mesh = ProceduralMeshes.Grid(1, 1, -0.5f, -0.5f, 0, 1) }],
        MeshInstances = plates,
    });

    /// <summary>Traces a ray and, per segment, the chord result and the refined result.</summary>
    private sealed class Probe(SceneSnapshot snapshot, RayState3 ray) : ITransportConsumer
    {
        public readonly List<RaySeg> Chain = [];
        public readonly List<RayState3> Starts = [];
        public readonly List<(bool ChordHit, bool RefinedHit, Double3 RefinedPoint, double PathToHit, long RetraceSteps)> PerSegment = [];
        public double Tau;

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            var buffer = new SegmentChainBuffer<TStart>();
            var sink = new ChainSink<TStart>(buffer, 1 << 16);
            transport.Advance(ray, ref sink, ref sink);
            var geometry = new BVHGeometryQueryProvider(snapshot);
            Tau = snapshot.Render.RefineRelativeTolerance * snapshot.SceneScale;
            double traveledA = 0;
            for (int j = 0; j < buffer.Count; j++)
            {
                RaySeg seg = buffer.Slice(j, 1)[0];
                TStart start = buffer.Starts(j, 1)[0];
                Chain.Add(seg); Starts.Add((RayState3)(object)start);
                bool chord = geometry.ClosestHit(seg, out _, out _);
                bool refined = chord;
                Double3 point = default;
                double path = -1;
                long retraceSteps = 0;
                if (seg.RadiusBound > Tau && geometry.CapsuleTouchesSurface(seg))
                {
                    refined = CurvedHitRefiner<TTransport, TStart, BVHGeometryQueryProvider>.Refine(transport, geometry, Tau, start, seg, traveledA, out var r);
                    point = r.HitInfo.Position; path = r.PathToHit; retraceSteps = r.Steps;
                }
                PerSegment.Add((chord, refined, point, path, retraceSteps));
                traveledA = seg.TraveledB;
            }
        }
    }

    /// <summary>First hit of the dense chain against the brute-force provider.</summary>
    private static (bool Hit, Double3 Point) DenseReference(SceneSnapshot dense, RayState3 ray)
    {
        var probe = new Probe(dense, ray);
        TransportSelector.Run(dense, probe);
        var brute = new OfflineMeshQueryProvider(dense);
        foreach (RaySeg seg in probe.Chain)
            if (brute.ClosestHit(seg, out GeometryHit h, out _)) return (true, h.Position);
        return (false, default);
    }

    [Fact]
    public void SurfaceTheChordMissesButThePathCrossesIsFoundWithinTau()
    {
        // Trace without geometry, take a strongly curved segment, and put a small plate across the true path at the
        // segment's mid-arc: smaller than the path's distance from the chord there, so the chord passes beside it.
        var empty = new Probe(Snapshot(Coarse), Ray);
        TransportSelector.Run(Snapshot(Coarse), empty);
        int j = empty.Chain.FindIndex(s => s.RadiusBound > 0.02);
        Assert.True(j >= 0, "the lens must bend a segment strongly");
        RaySeg seg = empty.Chain[j];
        var mid = new Probe(Snapshot(Dense), new RayState3(empty.Starts[j].Position, empty.Starts[j].Direction, empty.Starts[j].PathLength));
        TransportSelector.Run(Snapshot(Dense), mid);
        double half = 0.5 * (seg.TraveledB - empty.Starts[j].PathLength);
        RaySeg at = mid.Chain.Find(s => s.TraveledB >= empty.Starts[j].PathLength + half);
        Double3 p = at.B, tangent = (at.B - at.A).Normalized();
        Double3 chordMid = (seg.A + seg.B) * 0.5;
        double sag = (p - chordMid).Length();
        Assert.True(sag > 0.002, $"sagitta {sag}");
        // Plate: the unit grid (z = 0 plane, x, y in [−½, ½]) scaled to 0.5·sag and turned so its normal is the tangent.
        Double3 zAxis = tangent, xAxis = Double3.Cross(zAxis, Math.Abs(zAxis.Y) < 0.9 ? Double3.UnitY : Double3.UnitX).Normalized(), yAxis = Double3.Cross(zAxis, xAxis);
        double size = 0.5 * sag;
        var plate = new MeshInstanceDesc { Path = "objects/plate", WorldFromLocal = Affine3.FromColumns(xAxis * size, yAxis * size, zAxis * size, p) };

        var probe = new Probe(Snapshot(Coarse, plate), Ray);
        TransportSelector.Run(Snapshot(Coarse, plate), probe);
        Assert.DoesNotContain(probe.PerSegment, s => s.ChordHit);       // the premise: chords alone miss the plate
        int hitSeg = probe.PerSegment.FindIndex(s => s.RefinedHit);
        Assert.Equal(j, hitSeg);                                          // refinement finds it, on that segment

        // The guarantee is about the path integrated from the segment's recorded start state (Pass-1's own error up to
        // there is the integrator's, bounded by its tolerance, not by τ), so the dense reference starts there too.
        (bool denseHit, Double3 densePoint) = DenseReference(Snapshot(Dense, plate), probe.Starts[j]);
        Assert.True(denseHit);
        // τ = 1e-6 × scene scale bounds the refined hit's distance from the re-integrated path; that path (RK4, pieces of
        // ~0.008) differs from the dense one (RK4, h = 2e-4) by RK4's global error over one segment (O(h⁴) ≈ 1e-9) and the
        // dense chords' sagitta (~1e-8), so 2τ + 1e-7 is a bound the result cannot meet by luck (a chord answer is ~sag = 0.003 away).
        double err = (probe.PerSegment[hitSeg].RefinedPoint - densePoint).Length();
        Assert.True(err <= 2 * probe.Tau + 1e-7, $"refined hit {err:E3} from the dense reference, τ = {probe.Tau:E3}, R = {seg.RadiusBound}, L = {seg.TraveledB - probe.Starts[j].PathLength}, start {probe.Starts[j].Position} dir {probe.Starts[j].Direction} vs {empty.Starts[j].Position}");

        // The refinement is a hierarchy: it splits at most 8 ways per level and re-integrates further only where a
        // capsule touches the plate, so it takes far fewer re-trace steps than the √(R/τ) pieces (each at least one
        // step) of a one-level split into τ-wide pieces along the whole segment (measured: 24 steps for 149 pieces;
        // the one-level refinement this replaced took 75, which the bound rejects).
        double flat = Math.Ceiling(Math.Sqrt(seg.RadiusBound / probe.Tau));
        long steps = probe.PerSegment[hitSeg].RetraceSteps;
        Assert.True(steps * 4 < flat, $"{steps} re-trace steps; a one-level split re-integrates {flat} pieces");
    }

    [Fact]
    public void ThinPlateInTheLensIsNeverMissed()
    {
        // A plate through the lens centre, tilted, crossed by a fan of curved rays. Oracle: the dense brute-force trace.
        var plate = new MeshInstanceDesc { Path = "objects/plate", WorldFromLocal = Affine3.FromTrs(new Double3(0.1, 0, 0), new Double3(10, 70, 0), new Double3(0.9, 0.9, 0.9)) };
        SceneSnapshot coarse = Snapshot(Coarse, plate), dense = Snapshot(Dense, plate);
        int disagreements = 0, hits = 0, chordMisses = 0;
        for (int k = 0; k < 40; k++)
        {
            var ray = new RayState3(new Double3(-2, -0.8 + 0.04 * k, 0.3), new Double3(1, 0, -0.15));
            var probe = new Probe(coarse, ray);
            TransportSelector.Run(coarse, probe);
            (bool denseHit, Double3 densePoint) = DenseReference(dense, ray);
            bool refined = probe.PerSegment.Exists(s => s.RefinedHit);
            bool chord = probe.PerSegment.Exists(s => s.ChordHit);
            if (denseHit) hits++;
            if (denseHit && !chord) chordMisses++;
            if (refined != denseHit) disagreements++;
        }
        Assert.True(hits >= 10, $"only {hits} rays reach the plate");
        Assert.Equal(0, disagreements);
        _ = chordMisses; // informative only: whether chords alone miss depends on the plate's angle
    }

    [Fact]
    public void BudgetExhaustionIsCountedAndDeterministic()
    {
        var scene = new SceneDescription
        {
            Fields = [Lens],
            Render = Coarse with { RefinePixelBudget = 1, RefineFrameBudgetPerPixel = 1 },
            Camera = new CameraDesc { Width = 24, Height = 16, WorldFromCamera = Affine3.Translation(new Double3(0, 0, 3)), FovYDegrees = 50 },
            Meshes = [new MeshDesc { Name = "plate", Mesh = ProceduralMeshes.Grid(4, 4, -0.5f, -0.5f, 0, 0.25f) }],
            MeshInstances = [new MeshInstanceDesc { Path = "objects/plate", WorldFromLocal = Affine3.FromTrs(default, new Double3(0, 80, 0), new Double3(1.6, 1.6, 1.6)) }],
        };
        FilmBuffer Render(int threads, int rowsPerBand)
        {
            var options = new RenderOptions { Threads = threads, RowsPerBand = rowsPerBand };
            return FrameRenderer.Render(SnapshotBuilder.Build(scene), options, new RenderStats());
        }
        FilmBuffer a = Render(1, 1), b = Render(2, 5);
        Assert.True(a.Refinement.BudgetFallbacks > 0, "a budget of one refinement per pixel must run out");
        Assert.Equal(a.Refinement.Refined, b.Refinement.Refined);
        Assert.Equal(a.Refinement.BudgetFallbacks, b.Refinement.BudgetFallbacks);
        Assert.Equal(a.Radiance, b.Radiance);
        Assert.Equal(a.RefinedSegments, b.RefinedSegments);
        Assert.All(a.RefinedSegments, n => Assert.True(n <= 1));
        // With room in the budget nothing falls back.
        scene = scene with { Render = Coarse };
        Assert.Equal(0, Render(2, 4).Refinement.BudgetFallbacks);
    }
}
