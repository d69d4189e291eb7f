using System;
using System.Globalization;
using System.Reflection;
using System.Runtime.ExceptionServices;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Grin;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;

namespace XPrimeRay.GpuBackend.Gordon;

/// <summary>
/// A scene whose GRIN media sit on its metric (a curved Gordon medium, e.g. kerr-lens): the CPU's own transport, chosen and
/// validated by its <see cref="TransportSelector"/> (the media's index jumps, speeds and timelike 4-velocity checked as on
/// the CPU), re-instantiated over device tables of the same medium with the SIMD-free integrator; Pass-1
/// and Pass-2 on the device (<see cref="CurvedGordonKernel{TBackground, TIntegrator}"/>: each segment tested against the device
/// geometry as it is produced), the rays it routes to the host (a segment the CPU would refine) traced again recording their
/// chains for the CPU's own deferred Pass-2 over the same SIMD-free transport, and every ray shaded on the host
/// (<see cref="DeviceBandLoop"/>).
/// </summary>
internal static class CurvedGordonRenderer
{
    public static FilmBuffer Render(GpuDevice device, SceneSnapshot snapshot, RenderOptions options, RenderStats stats, int batchRays, int slotsPerRay)
    {
        MetricDesc metric = snapshot.Metric ?? throw new ArgumentException("a curved Gordon medium needs a metric scene", nameof(snapshot));
        var pick = new Pick(device, snapshot, options, stats, batchRays, slotsPerRay);
        TransportSelector.RunGeodesic(metric, TetradLaunch.ForCamera(snapshot.Camera, metric.Observer, metric.OrbitRadius), pick, snapshot);
        return pick.Film ?? throw new ConfigRefusedException("gpu backend: the scene's media on its metric are not the exact analytic fields the kernel reads; render it with --backend core.");
    }

    private sealed class Pick(GpuDevice device, SceneSnapshot snapshot, RenderOptions options, RenderStats stats, int batchRays, int slotsPerRay)
        : IGeodesicTransportConsumer
    {
        private static readonly MethodInfo RenderMethod = typeof(Pick).GetMethod(nameof(OnDevice), BindingFlags.NonPublic | BindingFlags.Instance)!;

        public FilmBuffer? Film;

        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            Type m = typeof(TMetric);
            if (!m.IsGenericType || m.GetGenericTypeDefinition() != typeof(CurvedGordonMetric<,,>) || m.GetGenericArguments()[1] != typeof(FieldSystem)
                || m.GetGenericArguments()[2] != typeof(CurvedMedium)) return;
            Type scalar = default(TIntegrator).Kind switch
            {
                IntegratorKind.DOPRI5 => typeof(ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>),
                IntegratorKind.RK4 => typeof(ScalarStateIntegrator<RungeKutta4<ScalarRayState4>>),
                IntegratorKind.RKF45 => typeof(ScalarStateIntegrator<RungeKuttaFehlberg45<ScalarRayState4>>),
                _ => throw new NotSupportedException($"no SIMD-free form of {default(TIntegrator).Kind} for GPU kernels"),
            };
            // One reflective call per frame: the background and integrator types are only known here.
            try { Film = (FilmBuffer)RenderMethod.MakeGenericMethod(m.GetGenericArguments()[0], typeof(TIntegrator), scalar).Invoke(this, [transport])!; }
            catch (TargetInvocationException e) when (e.InnerException is { } inner) { ExceptionDispatchInfo.Capture(inner).Throw(); }
        }

        private FilmBuffer OnDevice<TBackground, TCpu, TScalar>(GeodesicTransport<CurvedGordonMetric<TBackground, FieldSystem, CurvedMedium>, TCpu> t)
            where TBackground : struct, IMetricField where TCpu : struct, IIntegrator<RayState4> where TScalar : struct, IIntegrator<RayState4>
        {
            CurvedGordonMetric<TBackground, FieldSystem, CurvedMedium> cpu = t.Metric;
            CurvedMedium medium = cpu.Medium;
            RefuseCameraInMedia(t.Launch.Origin, medium.Media);
            Accelerator a = device.Accelerator;
            using var owner = new DeviceBuffers();
            var flat = FlatFieldTable.Of(snapshot.Fields, snapshot.FieldParams);
            var records = ViewValues<FieldRecord>.Upload(a, flat.Records, owner);
            var parameters = ViewValues<float>.Upload(a, flat.Parameters, owner);
            var index = new TableField<DeviceFieldTable>(new DeviceFieldTable(records.View, records.Count, parameters.View));
            var onDevice = new FlatCurvedMedium<ViewValues<Aabb3>, ViewValues<FlatVelocityRegion>>(medium.Placement, medium.Media.Union,
                ViewValues<Aabb3>.Upload(a, medium.Media.Boxes, owner), ViewValues<FlatVelocityRegion>.Upload(a, FlatVelocityRegion.Of(medium.Velocity), owner));
            var metric = new CurvedGordonMetric<TBackground, TableField<DeviceFieldTable>, FlatCurvedMedium<ViewValues<Aabb3>, ViewValues<FlatVelocityRegion>>>(
                cpu.Background, index, onDevice);
            int spp = Math.Max(1, snapshot.Camera.SamplesPerPixel);
            var frame = new CurvedGordonFrame<TBackground, TScalar>
            {
                // The camera lies outside the media's box (checked above), so the tetrad built here reads no device table.
                Transport = new(metric, t.Settings, t.Launch, t.Disk, t.Placement), Metric = metric,
                Launch = t.Launch, CameraTetrad = t.CameraTetrad, TimeDirection = t.Settings.TimeDirection,
                Camera = new PinholeCamera(snapshot.Camera), Seed = snapshot.Render.Seed, Width = snapshot.Camera.Width,
                SamplesPerPixel = spp, Samples = spp, MaxSegmentsPerRay = options.MaxSegmentsPerRay,
            };
            var host = new GeodesicTransport<CurvedGordonMetric<TBackground, FieldSystem, CurvedMedium>, TScalar>(cpu, t.Settings, t.Launch, t.Disk, t.Placement);
            var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
            var bands = new BandRenderer<GeodesicTransport<CurvedGordonMetric<TBackground, FieldSystem, CurvedMedium>, TScalar>, GeodesicSegmentStart,
                BVHGeometryQueryProvider>(snapshot, host, new BVHGeometryQueryProvider(snapshot), film, options.MaxSegmentsPerRay, deferPass2: true);
            int rowsPerBand = Math.Max(1, batchRays / (film.Width * spp));
            var launcher = new Launcher<TBackground, TScalar>(device, frame);
            var chains = new DeviceChainSource<GeodesicSegmentStart, RayOutcome, Launcher<TBackground, TScalar>>(launcher, film.Width, spp,
                Math.Min(slotsPerRay, options.MaxSegmentsPerRay), options.MaxSegmentsPerRay);
            DeviceGeometry geometry = DeviceGeometryBuilder.Upload(a, snapshot, owner);
            var policy = DeviceRefinePolicy.Of(RefinePolicy.Of(snapshot, host.CanRetrace));
            var hits = new HitLauncher<TBackground, TScalar>(device, frame, geometry, policy);
            var source = new DeviceHitSource<GeodesicSegmentStart, RayOutcome, HitLauncher<TBackground, TScalar>, Launcher<TBackground, TScalar>>(
                hits, chains, film.Width, spp);
            DeviceBandLoop.Run(bands, source, y0 => hits.Row0 = launcher.Row0 = y0, film, 0, spp, rowsPerBand, options, stats);
            return film;
        }

        /// <summary>The transport builds the camera's observer tetrad on the host, where device tables cannot be read.</summary>
        private void RefuseCameraInMedia(Double3 camera, CurvedMediaSupport media)
        {
            if (!media.Union.Contains(camera)) return;
            string F(double v) => v.ToString("G6", CultureInfo.InvariantCulture);
            throw new ConfigRefusedException($"gpu backend: the camera at ({F(camera.X)}, {F(camera.Y)}, {F(camera.Z)}) is inside the box of the media on the metric "
                + $"(fields {string.Join(", ", media.Paths.ToArray())}), where the camera's observer frame depends on the medium and is built on the host, which cannot read "
                + "the device's tables; move the camera out of the media's box or render it with --backend core.");
        }
    }

    /// <summary>The curved-medium hit kernel of one background × integrator (compiled once per device) over the frame's current band.</summary>
    private sealed class HitLauncher<TBackground, TScalar>(GpuDevice device, CurvedGordonFrame<TBackground, TScalar> frame, DeviceGeometry geometry,
        DeviceRefinePolicy policy) : IHitLauncher<GeodesicSegmentStart, RayOutcome>
        where TBackground : struct, IMetricField where TScalar : struct, IIntegrator<RayState4>
    {
        public int Row0 { set => frame.Row0 = value; }

        public Accelerator Accelerator => device.Accelerator;

        public void Launch(int rays, ArrayView<RayOutcome> outcomes, ArrayView<DeviceHit<GeodesicSegmentStart>> hits)
        {
            CurvedGordonKernel<TBackground, TScalar>.HitsOn(device)(rays, frame, geometry, policy, outcomes, hits);
            device.Accelerator.Synchronize();
        }
    }

    /// <summary>The curved-medium chain kernel of one background × integrator (compiled once per device) over the frame's current band.</summary>
    private sealed class Launcher<TBackground, TScalar>(GpuDevice device, CurvedGordonFrame<TBackground, TScalar> frame)
        : IChainLauncher<GeodesicSegmentStart, RayOutcome>
        where TBackground : struct, IMetricField where TScalar : struct, IIntegrator<RayState4>
    {
        public int Row0 { set => frame.Row0 = value; }

        public Accelerator Accelerator => device.Accelerator;

        public void Launch(ArrayView<int> rays, int slots, DeviceChains<GeodesicSegmentStart> chains, ArrayView<RayOutcome> outcomes)
        {
            CurvedGordonKernel<TBackground, TScalar>.On(device)((int)rays.Length, frame, rays, chains, slots, outcomes);
            device.Accelerator.Synchronize();
        }
    }
}
