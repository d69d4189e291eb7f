using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity.Wormholes;

/// <summary>
/// Objects inside mouth balls under the tabled passage: the tabled path's chords carry a bound
/// (<see cref="WormholeAtlasTransport{TProfile, TIntegrator}.TabledPathBound"/>), and curved-hit refinement re-integrates
/// only the halves whose capsule touches a surface. Oracles: the integrated passage (with the same refinement), and a
/// brute-force integration (tolerance 1e-12, steps ≤ 0.002 r, every step's chord tested, no refinement).
/// </summary>
public class AtlasMouthHitTests
{
    private readonly ITestOutputHelper _out;
    public AtlasMouthHitTests(ITestOutputHelper output) { _out = output; }

    private const double CameraDistance = 6;

    /// <summary>
    /// Mouth A (universe 0) and B (universe 1) at their origins, ρ = 1, ball radius R = 1.75; spheres inside the balls
    /// between the throat sphere and the ball's: two in A's (radius 0.25, 1.36 from the centre on the camera's side and 1.34
    /// behind, seen by rays turned back), one in B's (radius 0.3, 1.37 out, where rays that passed the throat come out).
    /// </summary>
    private static SceneDescription Scene(AtlasPassage? passage) => new()
    {
        Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0, 0, CameraDistance)), FovYDegrees = 40, Width = 31, Height = 31 },
        Primitives = [Ball("near/front", new Double3(0.7, 0.6, 1.0), 0.25), Ball("near/behind", new Double3(1.2, 0, -0.6), 0.25)],
        Atlas = new AtlasDesc
        {
            Universes = [new SceneDescription { Name = "far", Primitives = [Ball("far/inMouth", new Double3(1.0, 0.5, 0.8), 0.3)] }],
            Wormholes = [new WormholeDesc { Rho = 1, HalfLength = 0.4, FlareWidth = 1.5, A = new MouthDesc(), B = new MouthDesc { Universe = 1 } }],
            Passage = passage,
        },
    };

    private static PrimitiveDesc Ball(string path, Double3 centre, double radius) =>
        new() { Path = path, Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(centre, default, new Double3(radius, radius, radius)) };

    /// <summary>A ray's first hit; <c>Incidence</c>: |cos| of the angle between the hit chord and the surface normal.</summary>
    private readonly record struct RayHit(bool Hit, int Universe, int Instance, Double3 Position, double Path, long Steps, double Incidence);

    private static RayHit Cast(in WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>> transport, SceneSnapshot snapshot, RefinePolicy policy, RayState3 ray)
    {
        var tally = new RefineTally { RowLeft = long.MaxValue, PixelLeft = long.MaxValue };
        var sink = new RefinedFirstHitSink<WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>, AtlasSegmentStart, AtlasGeometryQueryProvider, NullSink>(
            new(transport, new AtlasGeometryQueryProvider(snapshot), policy, tally), default);
        TransportResult r = transport.Advance(ray, ref sink, ref sink);
        ref var s = ref sink.Search;
        double incidence = s.Hit ? Math.Abs(Double3.Dot(s.HitDirection.Normalized(), s.HitInfo.Normal.Normalized())) : 0;
        return new RayHit(s.Hit, s.HitUniverse, s.HitInfo.InstanceIndex, s.HitInfo.Position, s.PathToHit, r.Steps + s.Tally.Steps, incidence);
    }

    /// <summary>
    /// Windows of camera-ray slopes (x, y, half-width), each round where one sphere is seen: the front one directly, the
    /// far one through the throat (rays of b ≈ 0.25 come out of B on their own azimuth), the one behind by rays turned back
    /// round the throat (b ≈ 1.2, just outside the critical b = 1).
    /// </summary>
    private static readonly (double X, double Y, double Half)[] Windows = [(0.14, 0.12, 0.05), (0.045, 0.022, 0.012), (0.21, 0, 0.02)];

    private static RayState3 Ray((double X, double Y, double Half) window, int i, int j, int n) =>
        new(new Double3(0, 0, CameraDistance), new Double3(window.X + window.Half * (2.0 * i / (n - 1) - 1), window.Y + window.Half * (2.0 * j / (n - 1) - 1), -1));

    [Fact]
    public void TabledHitsInsideMouthsMatchTheIntegratedPassageAndBruteForce()
    {
        SceneSnapshot tabledScene = SnapshotBuilder.Build(Scene(null)), integratedScene = SnapshotBuilder.Build(Scene(AtlasPassage.Integrated));
        var tabled = AtlasTransportSelector.Build(tabledScene);
        var integrated = AtlasTransportSelector.Build(integratedScene);
        Assert.True(tabled.Tabled && tabled.Occupied(0, 1) && tabled.Occupied(0, -1));
        Assert.False(integrated.Tabled);
        var policy = RefinePolicy.Of(tabledScene, tabled.CanRetrace);
        Assert.True(policy.Enabled);
        // Brute force: the chart integrated at 1e-12 with steps of at most 0.004 r, whose chords stray from the path by
        // about h²κ/8 ≈ 6e-6 (h ≤ 0.007, κ ≲ 1 in the ball), every chord tested and none refined.
        WormholeSceneGraph<CompactFlareProfile> graph = AtlasTransportSelector.Graph(tabledScene.Atlas!.Desc);
        var brute = new WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>(graph,
            new GeodesicSettings(1e-12, initialStep: 1e-4, minStep: 1e-12, maxStep: 1e3, maxStepFractionOfRadius: 0.004, maxSteps: 1_000_000), 0, 16, 1e3);
        RefinePolicy chords = policy with { Enabled = false };
        const int n = 5;
        int hits = 0, farHits = 0, mismatches = 0, compared = 0;
        double worstIntegrated = 0, worstBrute = 0, worstPath = 0;
        long tabledSteps = 0, integratedSteps = 0;
        foreach (var window in Windows)
        for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
        {
            RayState3 ray = Ray(window, i, j, n);
            RayHit t = Cast(tabled, tabledScene, policy, ray), g = Cast(integrated, integratedScene, policy, ray), b = Cast(brute, tabledScene, chords, ray);
            tabledSteps += t.Steps; integratedSteps += g.Steps;
            // A ray that grazes a sphere within the brute force's chord error may go either way; none of this grid does.
            if (t.Hit != b.Hit || g.Hit != b.Hit) { mismatches++; continue; }
            if (!b.Hit) continue;
            Assert.Equal((b.Universe, b.Instance), (t.Universe, t.Instance));
            Assert.Equal((b.Universe, b.Instance), (g.Universe, g.Instance));
            hits++; farHits += b.Universe;
            compared++;
            // A path error δ across the ray moves a hit by about δ / cos(incidence) along it: compare δ.
            worstIntegrated = Math.Max(worstIntegrated, Double3.Distance(t.Position, g.Position) * b.Incidence);
            worstBrute = Math.Max(worstBrute, Double3.Distance(t.Position, b.Position) * b.Incidence);
            worstPath = Math.Max(worstPath, Math.Abs(t.Path - b.Path) * b.Incidence);
        }
        _out.WriteLine($"{hits} hits ({farHits} in universe 1) of {Windows.Length * n * n} rays, {mismatches} classification mismatches; tabled vs integrated {worstIntegrated:E2}, " +
            $"vs brute force {worstBrute:E2}, path {worstPath:E2} (each times the incidence cosine); τ = {policy.Tau:E2}; steps tabled {tabledSteps}, integrated {integratedSteps}");
        Assert.Equal(0, mismatches);
        Assert.True(hits > 20 && farHits > 5, "both in-mouth spheres are seen");
        // Tolerances, on the hit's offset across the ray (its distance times the incidence cosine): the refinement resolves
        // each hit to τ = 1e-6 × scene scale (7e-6 here); the tabled path's middle is placed by the table's sweep (1e-6 rad
        // of the table's bound on a radius ≤ 1.75); brute force's own chords bow by ~6e-6. 1e-4 is several times their sum.
        Assert.True(worstIntegrated < 1e-4, $"tabled vs integrated {worstIntegrated}");
        Assert.True(worstBrute < 1e-4, $"tabled vs brute force {worstBrute}");
        Assert.True(worstPath < 1e-4, $"path length {worstPath}");
    }

    [Fact]
    public void RefinedTabledPassageIntegratesLessThanTheIntegratedOne()
    {
        // Over a 9 × 9 grid spanning the whole ball (most rays pass far from the three spheres), the integration steps each
        // passage takes, its re-integrations for refinement included: the tabled one integrates only the halves whose bound
        // touches a sphere. A deterministic count, not a timing.
        SceneSnapshot tabledScene = SnapshotBuilder.Build(Scene(null)), integratedScene = SnapshotBuilder.Build(Scene(AtlasPassage.Integrated));
        var tabled = AtlasTransportSelector.Build(tabledScene);
        var integrated = AtlasTransportSelector.Build(integratedScene);
        var policy = RefinePolicy.Of(tabledScene, true);
        long tabledSteps = 0, integratedSteps = 0;
        const int n = 9;
        for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
        {
            RayState3 ray = Ray((0, 0, 0.3), i, j, n);
            RayHit t = Cast(tabled, tabledScene, policy, ray), g = Cast(integrated, integratedScene, policy, ray);
            Assert.Equal(g.Hit, t.Hit);
            tabledSteps += t.Steps; integratedSteps += g.Steps;
        }
        _out.WriteLine($"steps over {n * n} rays: tabled {tabledSteps}, integrated {integratedSteps} ({(double)tabledSteps / integratedSteps:F2})");
        // Measured 0.66 (1,949 against 2,931); 0.8 leaves room for a change of τ or of the table without hiding a return to integrating every ball visit.
        Assert.True(tabledSteps < 0.8 * integratedSteps, $"tabled {tabledSteps} against integrated {integratedSteps}");
    }
}

/// <summary>
/// The tabled chords' bound (<see cref="WormholeAtlasTransport{TProfile, TIntegrator}.TabledPathBound"/>) against the path
/// it bounds: random rays into mouth A (rotated, scale 2) of a ball occupied on both sides, the true path traced by the
/// integrated passage at tolerance 1e-11, every chart-step end inside the ball within the bound of its half's chord.
/// </summary>
public class TabledPathBoundTests
{
    private readonly ITestOutputHelper _out;
    public TabledPathBoundTests(ITestOutputHelper output) { _out = output; }

    private static readonly MouthPlacement A = new(0, Affine3.FromTrs(new Double3(3, -2, 1), new Double3(10, 20, 30), Double3.One), 2);
    private static readonly MouthPlacement B = new(1, Affine3.FromTrs(new Double3(-5, 4, 0), new Double3(-40, 0, 70), Double3.One), 0.5);

    [Fact]
    public void TrueInBallPathStaysWithinItsHalfChordsBound()
    {
        var graph = AtlasTestKit.TwoUniverses(A, B);
        // The table at the atlas's default tolerance (1e-9), the reference path at 1e-11.
        var settings = new GeodesicSettings(1e-9, initialStep: 1e-3, minStep: 1e-10, maxStep: 1e3, maxStepFractionOfRadius: 0.1, maxSteps: 100_000);
        var reference = new GeodesicSettings(1e-11, initialStep: 1e-3, minStep: 1e-10, maxStep: 1e3, maxStepFractionOfRadius: 0.1, maxSteps: 100_000);
        var exact = new WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>(graph, reference, 0, 16, 1e4);
        var tabled = new WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>(graph, settings, 0, 16, 1e4, tabled: true, occupied: [true, true]);
        var random = new Random(5);
        int rays = 0, points = 0, ballBounds = 0;
        double worst = double.NegativeInfinity, tightness = 0;
        for (int i = 0; i < 60; i++)
        {
            Double3 from = Unit(random) * 10, target = Unit(random) * (1.75 * random.NextDouble());
            Double3 origin = A.PointToWorld(from), direction = A.DirectionToWorld((target - from).Normalized());
            AtlasResult e = AtlasTestKit.Trace(in exact, origin, direction, out List<RaySeg> path, out _);
            AtlasResult t = AtlasTestKit.Trace(in tabled, origin, direction, out List<RaySeg> chords, out _);
            if (e.Crossings != t.Crossings || e.MouthVisits != 1) continue;
            // The first ball visit's two bounded chords (straight runs have RadiusBound 0).
            List<RaySeg> halves = chords.FindAll(s => s.RadiusBound > 0);
            Assert.Equal(2, halves.Count);
            MouthPlacement exitMouth = e.Crossings == 1 ? B : A;
            // Chart-step ends inside a ball, in path order, with the universe of each.
            var inBall = new List<(Double3 P, bool Far)>();
            foreach (RaySeg s in path)
            {
                MouthPlacement m = s.Universe == 0 ? A : B;
                if (s.RadiusBound > 0 && Double3.Distance(s.B, m.Centre) <= 1.75 * m.Scale * (1 + 1e-9)) inBall.Add((s.B, s.Universe == 1));
            }
            // The middle: the throat for a crossing ray (where the universe changes), the nearest point to A's centre otherwise.
            int middle = e.Crossings == 1 ? inBall.FindIndex(q => q.Far) : inBall.FindIndex(q => false);
            if (e.Crossings == 0)
            {
                double least = double.PositiveInfinity;
                for (int k = 0; k < inBall.Count; k++)
                    if (Double3.Distance(inBall[k].P, A.Centre) < least) { least = Double3.Distance(inBall[k].P, A.Centre); middle = k; }
            }
            for (int k = 0; k < inBall.Count; k++)
            {
                // The turning point belongs to both halves (test it against the entry half, whose chord ends there); a
                // crossing ray's points are in the entry half until the first one in the far universe.
                RaySeg chord = (e.Crossings == 1 ? k < middle : k <= middle) ? halves[0] : halves[1];
                double miss = DistanceToSegment(inBall[k].P, chord.A, chord.B) - chord.RadiusBound;
                worst = Math.Max(worst, miss / chord.RadiusBound);
                points++;
            }
            rays++;
            foreach (RaySeg h in halves)
            {
                double ball = 2 * 1.75 * (h.Universe == 0 ? A.Scale : exitMouth.Scale);
                if (h.RadiusBound >= ball) ballBounds++;
                tightness += h.RadiusBound / ball;
            }
        }
        var table = ThroatDeflection.Of<CompactFlareProfile, DormandPrince5<RayState4>>(in graph.Wormhole(0), settings);
        _out.WriteLine($"table meets its tolerance: {table.MeetsTolerance}, largest check-ray sweep miss {table.MaxSweepError:E2} rad");
        _out.WriteLine($"{rays} rays, {points} path points; largest (distance − bound)/bound {worst:E2}; mean bound / ball diameter {tightness / (2 * rays):F3}; {ballBounds} halves at the ball's bound");
        Assert.True(rays > 40 && points > 500);
        // The bound must hold: a point beyond it would be a surface the capsule test could miss. Slack 1e-7 of the bound
        // covers the 1e-11-tolerance path's own position error.
        Assert.True(worst <= 1e-7, $"a path point lies {worst:E2} of the bound beyond it");
    }

    private static double DistanceToSegment(Double3 x, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double t = Math.Clamp(Double3.Dot(x - a, ab) / ab.LengthSquared(), 0, 1);
        return (x - (a + ab * t)).Length();
    }

    private static Double3 Unit(Random random)
    {
        double z = 2 * random.NextDouble() - 1, phi = 2 * Math.PI * random.NextDouble(), s = Math.Sqrt(1 - z * z);
        return new Double3(s * Math.Cos(phi), s * Math.Sin(phi), z);
    }
}
