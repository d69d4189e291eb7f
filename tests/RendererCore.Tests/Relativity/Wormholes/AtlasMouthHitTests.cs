using System;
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

    private readonly record struct RayHit(bool Hit, int Universe, int Instance, Double3 Position, double Path, long Steps);

    private static RayHit Cast(in WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>> transport, SceneSnapshot snapshot, RefinePolicy policy, RayState3 ray)
    {
        var tally = new RefineTally { RowLeft = long.MaxValue, PixelLeft = long.MaxValue };
        var sink = new RefinedFirstHitSink<WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>, AtlasSegmentStart, AtlasGeometryQueryProvider, NullSink>(
            new(transport, new AtlasGeometryQueryProvider(snapshot), policy, tally), default);
        TransportResult r = transport.Advance(ray, ref sink, ref sink);
        ref var s = ref sink.Search;
        return new RayHit(s.Hit, s.HitUniverse, s.HitInfo.InstanceIndex, s.HitInfo.Position, s.PathToHit, r.Steps + s.Tally.Steps);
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
        const int n = 7;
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
            worstIntegrated = Math.Max(worstIntegrated, Double3.Distance(t.Position, g.Position));
            worstBrute = Math.Max(worstBrute, Double3.Distance(t.Position, b.Position));
            worstPath = Math.Max(worstPath, Math.Abs(t.Path - b.Path));
        }
        _out.WriteLine($"{hits} hits ({farHits} in universe 1) of {Windows.Length * n * n} rays, {mismatches} classification mismatches; tabled vs integrated {worstIntegrated:E2}, " +
            $"vs brute force {worstBrute:E2}, path {worstPath:E2}; τ = {policy.Tau:E2}; steps tabled {tabledSteps}, integrated {integratedSteps}");
        Assert.Equal(0, mismatches);
        Assert.True(hits > 20 && farHits > 5, "both in-mouth spheres are seen");
        // Tolerances: the refinement resolves each hit to τ = 1e-6 × scene scale; the tabled path's middle is placed by the
        // table's sweep (1e-6 rad of the table's bound on a radius ≤ 1.75); brute force's own chords err by ~1e-6. 1e-4 is
        // ten times their sum at the scene scale here.
        Assert.True(worstIntegrated < 1e-4, $"tabled vs integrated {worstIntegrated}");
        Assert.True(worstBrute < 1e-4, $"tabled vs brute force {worstBrute}");
        Assert.True(worstPath < 1e-4, $"path length {worstPath}");
    }
}
