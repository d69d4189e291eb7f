using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// Curved-hit refinement on geodesic segments (docs/GEOMETRY.md): where a segment's capsule touches a surface, the
/// renderer re-integrates the segment from its chart state (GeodesicTransport.Retrace) until the pieces are within τ,
/// so hits land on the integrated geodesic to τ instead of on a chord up to its sagitta away.
/// </summary>
public class GeodesicRefinementTests(ITestOutputHelper output)
{
    /// <summary>
    /// Schwarzschild (M = 1) lensing an opaque sphere (radius 4 at x = 30) seen from x = −40: every hit is a lensed
    /// image. Oracle: the same launch integrated at tolerance 10⁻¹² with steps ≤ 0.1 % of r (chord sagitta ≲ 10⁻⁷ M) and
    /// the first crossing of the sphere found chord by chord, exactly. The frame integrates at 10⁻¹¹ with steps up to the
    /// radius (long, bent segments), so its own path is within ~10⁻⁸ M of the oracle's; τ = 10⁻⁷ × scene scale ≈ 7.5·10⁻⁶ M.
    /// The guarantee puts the hit within τ of that path, and on the sphere, so within τ/sin(incidence) of the oracle's
    /// crossing: bound 3τ (incidence above 20°). Measured: 2.9·10⁻⁶ M refined, 5.7·10⁻⁵ M with refinement off (chord
    /// sagitta), where the same bound fails.
    /// </summary>
    [Fact]
    public void RefinedHitsLieOnTheIntegratedGeodesicWithinTau()
    {
        SceneDescription s = Scene(refine: true);
        (double worst, int hits, double tau, long refined) = WorstHitError(s);
        (double chordWorst, _, _, _) = WorstHitError(Scene(refine: false));
        output.WriteLine($"τ = {tau:E3} M; {hits} hits, {refined} segments refined; worst |hit − oracle| refined {worst:E3}, chord only {chordWorst:E3}");
        Assert.True(hits >= 20, $"only {hits} hits");
        Assert.True(refined > 0, "no segment was refined");
        Assert.True(worst <= 3 * tau, $"refined hit {worst:E3} from the oracle, τ = {tau:E3}");
        Assert.True(chordWorst > 3 * tau, $"scenario check: chord hits ({chordWorst:E3}) should be worse than the refined bound");
    }

    private static SceneDescription Scene(bool refine) => new()
    {
        Camera = new CameraDesc
        {
            Width = 32, Height = 32, FovYDegrees = 36,
            WorldFromCamera = Affine3.FromColumns(new Double3(0, -1, 0), new Double3(0, 0, 1), new Double3(-1, 0, 0), new Double3(-40, 0, 0)),
        },
        Primitives = [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(30, 0, 0), default, new Double3(4, 4, 4)) }],
        Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = default },
        Render = new RenderSettingsDesc { RefinePixelBudget = refine ? 64 : 0, RefineRelativeTolerance = 1e-7 },
        Metric = new MetricDesc { Kind = MetricKind.Schwarzschild, Tolerance = 1e-11, MaxStepFraction = 1, EscapeRadius = 200 },
    };

    private (double Worst, int Hits, double Tau, long Refined) WorstHitError(SceneDescription s)
    {
        SceneSnapshot snap = SnapshotBuilder.Build(s);
        var pixels = new List<(int, int)>();
        for (int y = 0; y < 32; y++) for (int x = 0; x < 32; x++) pixels.Add((x, y));
        var overlay = new DebugOverlayBus(pixels);
        FilmBuffer film = FrameRenderer.Render(snap, new RenderOptions { Threads = 2, Overlay = overlay }, new RenderStats());
        var oracle = new Oracle(snap);
        TransportSelector.RunGeodesic(s.Metric!, snap.Camera, oracle);
        double worst = 0;
        int hits = 0;
        foreach (DebugRay ray in overlay.Rays.Where(r => r.Hit))
        {
            hits++;
            Double3 truth = oracle.FirstCrossing(ray.X, ray.Y) ?? throw new Xunit.Sdk.XunitException($"pixel {ray.X},{ray.Y}: the oracle misses the sphere");
            worst = Math.Max(worst, (ray.HitPosition - truth).Length());
        }
        return (worst, hits, s.Render.RefineRelativeTolerance * snap.SceneScale, film.Refinement.Refined);
    }

    /// <summary>The frame's launches, integrated densely at 10⁻¹², and their first exact crossing of the sphere.</summary>
    private sealed class Oracle(SceneSnapshot snap) : IGeodesicTransportConsumer
    {
        private Func<int, int, Double3?>? _cross;

        public Double3? FirstCrossing(int x, int y) => _cross!(x, y);

        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            var reference = new GeodesicTransport<TMetric, DormandPrince5<RayState4>>(transport.Metric,
                new GeodesicSettings(tolerance: 1e-12, escapeRadius: 200, maxStepFractionOfRadius: 0.001, maxSteps: 10_000_000), transport.Launch, default);
            var camera = new RendererCore.CameraModel.PinholeCamera(snap.Camera);
            _cross = (x, y) =>
            {
                var points = new PolylineSink { Points = new List<Double3>() };
                reference.AdvanceScene(camera.GenerateRay(x, y, 0.5, 0.5), ref points);
                return PolylineSink.FirstSphereCrossing(points.Points, new Double3(30, 0, 0), 4);
            };
        }
    }
}
