using System;
using System.Collections.Generic;
using System.IO;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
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
using XPrimeRay.SceneHost.Tracing;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>Scene geometry in curved spacetime: lensed hits on the true geodesic, and objects kept in a wormhole's near universe.</summary>
public class MetricSceneGeometryTests(ITestOutputHelper output)
{
    private static SceneDescription LoadText(string json)
    {
        string dir = Path.Combine(Path.GetTempPath(), "xprimeray-metric-geometry-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(dir);
        try
        {
            string path = Path.Combine(dir, "scene.json");
            File.WriteAllText(path, json);
            return SceneLoading.Load(path);
        }
        finally { Directory.Delete(dir, true); }
    }

    /// <summary>
    /// Schwarzschild (M = 1) with an opaque sphere of radius 4 at x = 30, seen from x = −40. In flat space the sphere
    /// would cover the central 3.3°, all inside the hole's shadow (7.4°), so every hit is a lensed image (the Einstein
    /// ring near 12°). Oracle for each sampled hit: the same launch integrated at tolerance 10⁻¹² with steps ≤ 1 % of r,
    /// and the first crossing of the sphere found by brute force, chord by chord (exact line–sphere intersection).
    /// </summary>
    [Fact]
    public void LensedSphereHitsLieOnTheTrueGeodesic()
    {
        SceneDescription s = LoadText("""
            {
              "format": "xprimeray-scene/1",
              "camera": { "position": [-40, 0, 0], "lookAt": [0, 0, 0], "up": [0, 0, 1], "fovY": 36, "resolution": [24, 24] },
              "objects": [ { "type": "sphere", "center": [30, 0, 0], "radius": 4 } ],
              "background": { "type": "solid", "color": [0, 0, 0] },
              "metric": { "type": "Schwarzschild", "mass": 1, "escapeRadius": 200 }
            }
            """);
        SceneSnapshot snap = SnapshotBuilder.Build(s);
        var probe = new HitProbe(snap);
        TransportSelector.RunGeodesic(s.Metric!, snap.Camera, probe);
        output.WriteLine($"{probe.Hits} hit pixels; smallest off-axis angle {probe.SmallestHitAngle:F2}°; worst |hit − reference| {probe.WorstError:E2} over {probe.Checked} checked");
        Assert.True(probe.Hits >= 8, $"only {probe.Hits} pixels see the lensed sphere");
        Assert.True(probe.SmallestHitAngle > 7.4, $"a hit at {probe.SmallestHitAngle}° off axis, inside the shadow");
        // Production run: DOPRI5 at 10⁻⁸ on paths of ~80 M: position error ≲ 10⁻⁶ relative; the hit is then found on a
        // chord, whose sagitta at steps ≤ 0.1 r is bounded by the segment's RadiusBound (≲ 10⁻³ M here): 2·10⁻³ M.
        Assert.True(probe.Checked >= 8 && probe.WorstError < 2e-3, $"hit off the true geodesic by {probe.WorstError}");
    }

    private sealed class HitProbe(SceneSnapshot snap) : IGeodesicTransportConsumer
    {
        public int Hits, Checked;
        public double WorstError, SmallestHitAngle = double.PositiveInfinity;

        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            var camera = new PinholeCamera(snap.Camera);
            var geometry = new BVHGeometryQueryProvider(snap);
            var reference = new GeodesicTransport<TMetric, DormandPrince5<RayState4>>(transport.Metric,
                new GeodesicSettings(tolerance: 1e-12, escapeRadius: 200, maxStepFractionOfRadius: 0.01, maxSteps: 1_000_000), transport.Launch, default);
            var axis = new Double3(1, 0, 0);
            for (int py = 0; py < camera.Height; py++)
                for (int px = 0; px < camera.Width; px++)
                {
                    RayState3 ray = camera.GenerateRay(px, py, 0.5, 0.5);
                    var near = new FirstHitSink<BVHGeometryQueryProvider, NullSink>(geometry, default);
                    transport.AdvanceScene(ray, ref near);
                    if (!near.Hit) continue;
                    Hits++;
                    SmallestHitAngle = Math.Min(SmallestHitAngle, Math.Acos(Double3.Dot(ray.Direction, axis)) * 180 / Math.PI);
                    if (Hits % 3 != 0) continue; // a sample keeps the 10⁻¹² reference runs short
                    var chain = new PolylineSink { Points = new List<Double3>() };
                    reference.AdvanceScene(ray, ref chain);
                    Double3? truth = PolylineSink.FirstSphereCrossing(chain.Points, new Double3(30, 0, 0), 4);
                    Assert.True(truth.HasValue, $"pixel {px},{py}: the reference geodesic misses the sphere");
                    WorstError = Math.Max(WorstError, (near.HitInfo.Position - truth!.Value).Length());
                    Checked++;
                }
        }
    }


    private static string WormholeScene(string extraObject) => """
        {
          "format": "xprimeray-scene/1",
          "camera": { "position": [-10, 0, 0], "lookAt": [0, 0, 0], "up": [0, 0, 1], "fovY": 30, "resolution": [15, 15] },
          "objects": [
            { "name": "beside", "type": "sphere", "center": [-6, 1.6, 0], "radius": 0.5 }
        """ + extraObject + """
          ],
          "background": { "type": "solid", "color": [0, 0, 1] },
          "metric": { "type": "Ellis", "throatRadius": 1, "escapeRadius": 40,
                      "farBackground": { "type": "solid", "color": [1, 0, 0] } }
        }
        """;

    private const int ProbeX = 9, ProbeY = 7;

    /// <summary>
    /// Ellis wormhole (throat radius 1) seen from x = −10. Both sides of the throat embed in the same scene
    /// coordinates, so a ray that has crossed it passes through points that are also near-side positions. The test
    /// traces one pixel ray that crosses, puts a small sphere on a far-side point of its path (checked to be ≥ 1 away
    /// from the ray's near-side part), and renders: that pixel must not hit the sphere (objects live in the near
    /// universe) and must show the far sky (red), not the near one (blue). The same ray fed to a side-blind sink does
    /// hit the sphere, so the test fails if the near-side filter is lost. A near-side sphere is still hit.
    /// </summary>
    [Fact]
    public void WormholeGeometryStaysInTheNearUniverseAndTheFarSideHasItsOwnSky()
    {
        SceneDescription plain = LoadText(WormholeScene(""));
        var path = new PathProbe(SnapshotBuilder.Build(plain));
        TransportSelector.RunGeodesic(plain.Metric!, plain.Camera, path);
        Assert.True(path.FarPoint.HasValue, "scenario check: the probe pixel's ray should cross the throat");
        Double3 p = path.FarPoint!.Value;
        Assert.True(path.NearDistanceToFarPoint > 1, $"scenario check: the near-side path passes {path.NearDistanceToFarPoint} from the far point");
        string sphere = $$""", { "name": "far-coordinates", "type": "sphere", "center": [{{p.X:R}}, {{p.Y:R}}, {{p.Z:R}}], "radius": 0.5 }""";
        SceneDescription s = LoadText(WormholeScene(sphere));
        SceneSnapshot snap = SnapshotBuilder.Build(s);
        FilmBuffer film = FrameRenderer.Render(snap, new RenderOptions { Threads = 2 }, new RenderStats());

        int probe = ProbeY * 15 + ProbeX, centre = 7 * 15 + 7, corner = 0;
        Assert.Equal((byte)TerminationCode.Escaped, film.Termination[probe]);
        Assert.True(IsRed(film, probe), $"probe pixel {Rgb(film, probe)}: not the far sky");
        Assert.True(IsRed(film, centre), $"centre pixel (b = 0, through the throat) {Rgb(film, centre)}: not the far sky");
        Assert.True(film.Radiance[3 * corner + 2] > 0.5 && film.Radiance[3 * corner] < 0.01, $"corner pixel {Rgb(film, corner)}: not the near sky");

        var blind = new BlindProbe(snap);
        TransportSelector.RunGeodesic(s.Metric!, snap.Camera, blind);
        Assert.True(blind.ProbeHitsWhenSideBlind, "scenario check: the side-blind probe ray should hit the far-coordinates sphere");
        Assert.True(blind.BesideHit, "the near-side sphere was not hit");
        output.WriteLine($"far point {p}; near path ≥ {path.NearDistanceToFarPoint:F2} from it; side-blind hit instance {blind.ProbeInstance}");
    }

    /// <summary>
    /// `trace` tests geometry as the renderer does: a traced ray that crosses the Ellis throat passes, on the far side,
    /// through the coordinates of a near-side sphere placed there, and must not report hitting it, while its chain
    /// still records the far-side part (segments after the radius minimum at the throat).
    /// </summary>
    [Fact]
    public void TraceKeepsGeometryInTheNearUniverseAndRecordsTheFarSide()
    {
        var from = new Double3(-10, 0, 0);
        var dir = new Double3(1, 0.07, 0); // b ≈ 0.7 < throat radius 1: crosses
        SceneDescription plain = LoadText(WormholeScene(""));
        TraceReport first = GeodesicTracer.Trace(plain, plain.Metric!, from, dir);
        Assert.Equal(-1, first.Geodesic!.Side);
        int throat = 0;
        for (int i = 1; i < first.Segments.Count; i++) if (first.Segments[i].B.Length() < first.Segments[throat].B.Length()) throat = i;
        Double3? far = null;
        for (int i = throat + 1; i < first.Segments.Count && far is null; i++) if (first.Segments[i].B.Length() is > 4 and < 8) far = first.Segments[i].B;
        Assert.True(far.HasValue, "the far-side chain should reach radius 4–8");
        Double3 p = far!.Value;
        double nearGap = double.PositiveInfinity;
        for (int i = 0; i <= throat; i++) nearGap = Math.Min(nearGap, (first.Segments[i].B - p).Length());
        Assert.True(nearGap > 1, $"scenario check: the near part passes {nearGap} from the far point");
        string sphere = $$""", { "name": "far-coordinates", "type": "sphere", "center": [{{p.X:R}}, {{p.Y:R}}, {{p.Z:R}}], "radius": 0.5 }""";
        SceneDescription s = LoadText(WormholeScene(sphere));
        TraceReport second = GeodesicTracer.Trace(s, s.Metric!, from, dir);
        Assert.Null(second.Hit);
        Assert.Equal(TerminationCode.Escaped, second.Termination);
        Assert.Equal(first.Segments.Count, second.Segments.Count);
    }

    private static bool IsRed(FilmBuffer f, int i) => f.Radiance[3 * i] > 0.5 && f.Radiance[3 * i + 2] < 0.01;
    private static string Rgb(FilmBuffer f, int i) => $"({f.Radiance[3 * i]}, {f.Radiance[3 * i + 1]}, {f.Radiance[3 * i + 2]})";

    /// <summary>The probe pixel's chain with sides: its first far-side point 4–8 from the origin, and how close the near part comes to it.</summary>
    private sealed class PathProbe(SceneSnapshot snap) : IGeodesicTransportConsumer
    {
        public Double3? FarPoint;
        public double NearDistanceToFarPoint = double.PositiveInfinity;

        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            var rec = new Recorder { Segments = new List<RaySeg>() };
            transport.AdvanceScene(new PinholeCamera(snap.Camera).GenerateRay(ProbeX, ProbeY, 0.5, 0.5), ref rec);
            foreach (RaySeg seg in rec.Segments)
                if (seg.Universe == 1 && seg.B.Length() is > 4 and < 8) { FarPoint = seg.B; break; }
            if (FarPoint is not { } p) return;
            foreach (RaySeg seg in rec.Segments)
                if (seg.InSceneUniverse) NearDistanceToFarPoint = Math.Min(NearDistanceToFarPoint, Math.Min((seg.A - p).Length(), (seg.B - p).Length()));
        }
    }

    private struct Recorder : ISegmentSink
    {
        public List<RaySeg> Segments;
        public bool Accept(in RaySeg segment) { Segments.Add(segment); return true; }
    }

    /// <summary>Forgets each segment's universe before the geometry test: what a pipeline without the universe rule would do.</summary>
    private struct UniverseBlind<TInner> : ISegmentSink where TInner : struct, ISegmentSink
    {
        public TInner Inner;
        public bool Accept(in RaySeg segment) => Inner.Accept(segment with { Universe = 0 });
    }

    private sealed class BlindProbe(SceneSnapshot snap) : IGeodesicTransportConsumer
    {
        public bool ProbeHitsWhenSideBlind, BesideHit;
        public int ProbeInstance = -1;

        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            var camera = new PinholeCamera(snap.Camera);
            var geometry = new BVHGeometryQueryProvider(snap);
            var all = new UniverseBlind<FirstHitSink<BVHGeometryQueryProvider, NullSink>> { Inner = new(geometry, default) };
            transport.AdvanceScene(camera.GenerateRay(ProbeX, ProbeY, 0.5, 0.5), ref all);
            ProbeHitsWhenSideBlind = all.Inner.Hit;
            ProbeInstance = all.Inner.Hit ? all.Inner.HitInfo.InstanceIndex : -1;
            // The near-side sphere at (−6, 1.6, 0), 21.8° off the camera axis (outside this film): aim straight at it.
            var toward = new RayState3(new Double3(-10, 0, 0), new Double3(4, 1.6, 0));
            var near = new FirstHitSink<BVHGeometryQueryProvider, NullSink>(geometry, default);
            transport.AdvanceScene(toward, ref near);
            BesideHit = near.Hit;
        }
    }
}
