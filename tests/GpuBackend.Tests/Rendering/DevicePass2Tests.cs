using System;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Rendering;

/// <summary>
/// <c>render --backend gpu</c> with the device Pass-2: the film equals the CPU backend's (tolerances of
/// <see cref="FilmAgreement"/>: bit for bit on the CPU accelerator), every camera ray is counted once as searched on the device
/// or on the host, and the host's count is the oracle's: the camera rays whose CPU search (the CPU's own transport and
/// <see cref="RayHitSearch{TTransport, TStart, TGeometry}"/> over <see cref="BVHGeometryQueryProvider"/>) refined or fell back
/// on some segment. Which rays those are does not depend on budgets: the first segment that would be refined is reached by
/// the same chord tests whatever the budgets, so the oracle searches each ray with a single ray's budgets.
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class DevicePass2Tests(SharedDevice shared, Xunit.Abstractions.ITestOutputHelper output)
{
    /// <summary>Metric scenes given spheres and a box (as in <see cref="CpuAgreementTests"/>), with the scene's refinement and without.</summary>
    [Theory]
    [InlineData("kerr-disk", true)]
    [InlineData("kerr-disk", false)]
    [InlineData("wormhole", true)]
    public void MetricSceneWithGeometrySplitsPass2AsTheCpuRefines(string name, bool refine)
    {
        SceneDescription scene = Scenes.Load(name, 20, 14);
        scene = scene with
        {
            Primitives =
            [
                new PrimitiveDesc { Path = "beside", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0, 12, 8), default, new Double3(3, 3, 3)) },
                new PrimitiveDesc { Path = "behind", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(-30, -6, 0), default, new Double3(6, 6, 6)) },
                new PrimitiveDesc { Path = "front", Kind = PrimitiveKind.Box, WorldFromLocal = Affine3.FromTrs(new Double3(40, -9, -4), new Double3(20, 30, 0), new Double3(4, 4, 4)) },
            ],
        };
        Check(scene, refine, $"{name} with primitives, refinement {(refine ? "on" : "off")}", refine);
    }

    /// <summary>A metric scene with nothing to hit: the kernel runs each ray to its end, all of Pass-2 on the device.</summary>
    [Fact]
    public void MetricSceneWithoutGeometryRunsPass2OnTheDevice() => Check(Scenes.Load("kerr-disk", 20, 14), true, "kerr-disk", false);

    /// <summary>GRIN lenses in front of a mesh (mesh-lens, with its refinement and without) and of primitives (luneburg), and a flat Gordon medium (gordon-flow).</summary>
    [Theory]
    [InlineData("mesh-lens", true, true)]
    [InlineData("mesh-lens", false, false)]
    [InlineData("luneburg", true, true)]
    [InlineData("gordon-flow", true, false)]
    public void GrinSceneSplitsPass2AsTheCpuRefines(string name, bool refine, bool someRouted) =>
        Check(Scenes.Load(name, 20, 14), refine, $"{name}, refinement {(refine ? "on" : "off")}", someRouted);

    /// <summary>
    /// A curved Gordon medium (kerr-lens: a Luneburg lens on the Kerr metric) given a sphere behind the lens and one beside
    /// the hole: the curved-medium hit kernel tests each segment as it is produced, in and outside the medium.
    /// </summary>
    [Fact]
    public void ACurvedMediumWithGeometrySplitsPass2AsTheCpuRefines()
    {
        SceneDescription scene = Scenes.Load("kerr-lens", 20, 14);
        scene = scene with
        {
            Primitives =
            [
                new PrimitiveDesc { Path = "through-lens", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(40, 11, 7), default, new Double3(4, 4, 4)) },
                new PrimitiveDesc { Path = "beside", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(20, -15, 0), default, new Double3(5, 5, 5)) },
            ],
        };
        Check(scene, true, "kerr-lens with primitives", false);
        FilmBuffer cpu = new CoreBackend().RenderFrame(scene, new RenderOptions { Threads = 2 }, new RenderStats());
        int[] seen = new int[2];
        foreach (int id in cpu.InstanceId) if (id >= 0) seen[id]++;
        Assert.True(seen[0] > 3 && seen[1] > 3, $"pixels seeing each sphere: {seen[0]}, {seen[1]}");
    }

    /// <summary>
    /// A plane mirror inside a GRIN lens (MirrorInFieldRenderTests' scene): the host shades the device's hits with the
    /// path's tangent rebuilt from the hit piece's start state, as the CPU does (reflecting the chord moved edges by pixels).
    /// </summary>
    [Fact]
    public void AMirrorInAFieldReflectsThePathsTangentAsOnTheCpu()
    {
        var eye = Affine3.FromColumns(new Double3(Math.Cos(Math.PI / 4), 0, -Math.Sin(Math.PI / 4)), new Double3(0, 1, 0),
            new Double3(Math.Sin(Math.PI / 4), 0, Math.Cos(Math.PI / 4)), new Double3(1.7, 0.2, 1.9));
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = eye, FovYDegrees = 50, Width = 20, Height = 14 },
            Fields = [new FieldSourceDesc { Path = "fields/lens", Amplitude = 0.5, ROuter = 3 }],
            Primitives =
            [
                new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, MaterialIndex = 1, WorldFromLocal = Affine3.FromTrs(new Double3(1, 0.1, -0.7), default, new Double3(0.5, 0.5, 0.5)) },
                new PrimitiveDesc { Path = "objects/mirror", Kind = PrimitiveKind.Plane, MaterialIndex = 2, WorldFromLocal = Affine3.RotationZ(-Math.PI / 2) },
            ],
            Materials = [new MaterialDesc(), new MaterialDesc { Name = "ball", BaseColor = new Double3(0.9, 0.3, 0.1) },
                new MaterialDesc { Name = "mirror", Kind = MaterialKind.Mirror, BaseColor = new Double3(1, 1, 1) }],
            Background = new BackgroundDesc { Kind = BackgroundKind.Gradient, Top = new Double3(0.9, 0.6, 0.2), Bottom = new Double3(0.1, 0.3, 0.8) },
            Render = new RenderSettingsDesc { Integrator = RendererCore.Integrators.IntegratorKind.DOPRI5, Tolerance = 1e-10, Shadows = false },
        };
        // Refinement off: with it every ray here is routed to the host (the mirror is an infinite plane in the lens).
        Check(scene, false, "mirror in a lens, refinement off", false);
    }

    /// <summary><paramref name="someRouted"/>: the scene at this size has rays that bend near a surface (the oracle must find some).</summary>
    private void Check(SceneDescription scene, bool refine, string what, bool someRouted)
    {
        scene = scene with
        {
            Render = scene.Render with { Footprints = false, RefineRelativeTolerance = refine ? scene.Render.RefineRelativeTolerance : 0 },
        };
        var options = new RenderOptions { Threads = 2 };
        FilmBuffer cpu = new CoreBackend().RenderFrame(scene, options, new RenderStats());
        var stats = new RenderStats();
        FilmBuffer gpu = shared.Backend.RenderFrame(scene, options, stats);
        FilmAgreement.Assert(shared.Device, cpu, gpu, what);

        Assert.True(stats.HasDevicePass2, $"{what}: no Pass-2 split reported");
        Assert.Equal(stats.Rays, stats.DevicePass2Rays + stats.HostPass2Rays);
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);
        var oracle = new RoutedOracle(snapshot, options.MaxSegmentsPerRay);
        TransportSelector.Run(snapshot, oracle);
        output.WriteLine($"{what}: device {stats.DevicePass2Rays}, host {stats.HostPass2Rays}, oracle {oracle.Routed[0]} of {stats.Rays} rays");
        Assert.Equal(oracle.Routed[0], stats.HostPass2Rays);
        Assert.True(stats.DevicePass2Rays > 0, $"{what}: the device searched no ray");
        if (someRouted) Assert.True(stats.HostPass2Rays > 0, $"{what}: no ray was routed to the host");
        if (!refine) Assert.Equal(0, stats.HostPass2Rays);
    }

    /// <summary>Counts the camera rays (1 spp, pixel centres) whose CPU search refines or falls back on some segment.</summary>
    private readonly struct RoutedOracle(SceneSnapshot snapshot, int maxSegments) : ITransportConsumer
    {
        public readonly long[] Routed = new long[1];

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            var camera = new FilmCamera(snapshot.Camera);
            var geometry = new BVHGeometryQueryProvider(snapshot);
            var policy = RefinePolicy.Of(snapshot, transport.CanRetrace);
            for (int py = 0; py < snapshot.Camera.Height; py++)
            for (int px = 0; px < snapshot.Camera.Width; px++)
            {
                Assert.True(camera.TryGenerateRay(px + 0.5, py + 0.5, 0.5, 0.5, out RayState3 ray));
                var sink = new RefinedFirstHitSink<TTransport, TStart, BVHGeometryQueryProvider, Cap>(
                    new RayHitSearch<TTransport, TStart, BVHGeometryQueryProvider>(transport, geometry, policy, policy.SingleRay), new Cap(maxSegments));
                transport.Advance(ray, ref sink, ref sink);
                if (sink.Search.Tally.Refined + sink.Search.Tally.Fallbacks > 0) Routed[0]++;
            }
        }
    }

    /// <summary>The per-ray segment cap of the CPU's recorder: the segment that reaches it is the last.</summary>
    private struct Cap(int cap) : ISegmentSink
    {
        private int _count;

        public bool Accept(in RaySeg segment) => ++_count < cap;
    }
}
