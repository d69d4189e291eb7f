using System;
using System.Reflection;
using System.Runtime.ExceptionServices;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Gordon;
using XPrimeRay.GpuBackend.Grin;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Shading;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.GpuBackend;

/// <summary>
/// <see cref="BackendMode.Gpu"/>: the snapshot flattened into a <see cref="GeodesicFrame{TMetric, TIntegrator}"/>, every
/// camera ray (pixel × sample) traced by <see cref="GeodesicKernel{TMetric, TIntegrator}"/> on the device in batches of
/// <see cref="BatchRays"/>, and the outcomes shaded on the host in ray order (<see cref="EndShading"/>). Stages: "snapshot",
/// "trace" (kernel, including upload and download) and "shade". A metric scene with geometry, a GRIN (Tier-0) scene
/// (<see cref="GrinRenderer{TIntegrator}"/>) and a Gordon-media scene (<see cref="GordonRenderer{TIntegrator}"/>) run Pass-1
/// and Pass-2 on the device, the rays that need curved-hit refinement the CPU's own Pass-2 on the host, and every ray's
/// shading on the host; <see cref="RenderStats.HostPass2Rays"/> counts the latter. Scenes outside <see cref="GpuSceneSupport"/> are refused.
/// </summary>
public sealed class GpuRenderBackend(GpuDevice device) : IRenderBackend
{
    /// <summary>Rays per kernel launch (bounds device memory: 112 bytes each). Results do not depend on it.</summary>
    public int BatchRays { get; init; } = 1 << 18;

    public BackendMode Mode => BackendMode.Gpu;

    public GpuDevice Device => device;

    public FilmBuffer RenderFrame(SceneDescription scene, RenderOptions options, RenderStats stats)
    {
        GpuSceneSupport.Check(scene, options);
        // Footprints off unless set (the check refuses true): the host's shading of device rays then reads every lookup at
        // the ray's centre, whatever the tier, as the banner's "default (cpu backends on, gpu off)" says.
        scene = scene with { Render = scene.Render with { Footprints = false } };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene, stats);
        GpuSceneSupport.Check(snapshot);
        if (snapshot.Metric is null) return RenderGrin(snapshot, options, stats);
        if (TransportSelector.HasMedia(snapshot)) return CurvedGordonRenderer.Render(device, snapshot, options, stats, GrinBatchRays, GrinSlotsPerRay);
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        int spp = Math.Max(1, snapshot.Camera.SamplesPerPixel);
        var run = new Launch(this, snapshot, film, stats, options);
        GeodesicFrameBuilder.Build(snapshot, 0, spp, options.MaxSegmentsPerRay, run);
        return film;
    }

    /// <summary>
    /// Rays per launch of a kernel that records chains (GRIN scenes, metric scenes with geometry): bounds the chain buffers,
    /// <see cref="GrinSlotsPerRay"/> segments of 140 bytes (GRIN) or about 200 bytes (geodesic) each. Results do not depend on it.
    /// </summary>
    public int GrinBatchRays { get; init; } = 1 << 14;

    /// <summary>Segment slots per ray in a chain-recording launch; rays with more are traced again with room for all. Results do not depend on it.</summary>
    public int GrinSlotsPerRay { get; init; } = 32;

    private FilmBuffer RenderGrin(SceneSnapshot snapshot, RenderOptions options, RenderStats stats)
    {
        var pick = new GrinPick(this, snapshot, options, stats);
        TransportSelector.Run(snapshot, pick);
        return pick.Film ?? throw new ConfigRefusedException("gpu backend: the scene's transport is not the GRIN ray equation over analytic fields; render it with --backend core.");
    }

    /// <summary>Takes the CPU's own Tier-0 choice of transport and integrator and renders it through <see cref="GrinRenderer{TIntegrator}"/>.</summary>
    private sealed class GrinPick(GpuRenderBackend backend, SceneSnapshot snapshot, RenderOptions options, RenderStats stats) : ITransportConsumer
    {
        private static readonly MethodInfo RenderMethod = typeof(GrinPick).GetMethod(nameof(Render), BindingFlags.NonPublic | BindingFlags.Instance)!;

        public FilmBuffer? Film;

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            if (transport is GeodesicTransport<GordonMetric<FieldSystem, MediumVelocityField, FieldVolumes>, DormandPrince5<RayState4>> gordon)
            {
                Film = new GordonRenderer<DormandPrince5<RayState4>>(backend.Device, snapshot, gordon, options, stats, backend.GrinBatchRays, backend.GrinSlotsPerRay).Render();
                return;
            }
            Type t = typeof(TTransport);
            if (!t.IsGenericType || t.GetGenericTypeDefinition() != typeof(GrinRayTransport<,>) || t.GetGenericArguments()[0] != typeof(FieldSystem)) return;
            // Device buffers need unmanaged integrators, which the selector's struct constraint cannot promise: one reflective call per frame.
            try { Film = (FilmBuffer)RenderMethod.MakeGenericMethod(t.GetGenericArguments()[1]).Invoke(this, [transport])!; }
            catch (TargetInvocationException e) when (e.InnerException is { } inner) { ExceptionDispatchInfo.Capture(inner).Throw(); }
        }

        private FilmBuffer Render<TIntegrator>(GrinRayTransport<FieldSystem, TIntegrator> transport) where TIntegrator : unmanaged, IIntegrator<GrinState> =>
            new GrinRenderer<TIntegrator>(backend.Device, snapshot, transport, options, stats, backend.GrinBatchRays, backend.GrinSlotsPerRay).Render();
    }

    /// <summary>The compiled kernel of one metric × integrator (compiled once per device).</summary>
    private Action<Index1D, ArrayView<GeodesicFrame<TMetric, TIntegrator>>, ArrayView<RayOutcome>, long> KernelOf<TMetric, TIntegrator>()
        where TMetric : unmanaged, IMetricField where TIntegrator : unmanaged, IIntegrator<RayState4> =>
        (Action<Index1D, ArrayView<GeodesicFrame<TMetric, TIntegrator>>, ArrayView<RayOutcome>, long>)device.Kernels.GetOrAdd(
            typeof(GeodesicFrame<TMetric, TIntegrator>),
            _ => device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, ArrayView<GeodesicFrame<TMetric, TIntegrator>>, ArrayView<RayOutcome>, long>(
                GeodesicKernel<TMetric, TIntegrator>.Trace));

    private sealed class Launch(GpuRenderBackend backend, SceneSnapshot snapshot, FilmBuffer film, RenderStats stats, RenderOptions options)
        : IGeodesicFrameConsumer
    {
        private static readonly MethodInfo OnDeviceMethod = typeof(Launch).GetMethod(nameof(OnDevice), BindingFlags.NonPublic | BindingFlags.Instance)!;

        /// <summary>
        /// Device buffers need unmanaged types, which the transport selector's struct-constrained visitor cannot promise the
        /// compiler; every metric and integrator struct is unmanaged, so the one call per frame goes through reflection.
        /// </summary>
        public void Run<TMetric, TIntegrator>(GeodesicFrame<TMetric, TIntegrator> frame)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            try { OnDeviceMethod.MakeGenericMethod(typeof(TMetric), typeof(TIntegrator)).Invoke(this, [frame]); }
            catch (TargetInvocationException e) when (e.InnerException is { } inner) { ExceptionDispatchInfo.Capture(inner).Throw(); }
        }

        private void OnDevice<TMetric, TIntegrator>(GeodesicFrame<TMetric, TIntegrator> frame)
            where TMetric : unmanaged, IMetricField where TIntegrator : unmanaged, IIntegrator<RayState4>
        {
            Accelerator accelerator = backend.Device.Accelerator;
            if (snapshot.Instances.Count > 0) { WithGeometry(frame); return; }
            var kernel = backend.KernelOf<TMetric, TIntegrator>();
            long rays = (long)film.Width * film.Height * frame.Samples;
            int batch = (int)Math.Min(rays, Math.Max(1, backend.BatchRays));
            var shading = new EndShading(snapshot, film);
            var outcomes = new RayOutcome[batch];
            RowCounters counters = default;
            long done = 0;
            using MemoryBuffer1D<GeodesicFrame<TMetric, TIntegrator>, Stride1D.Dense> frameBuffer = accelerator.Allocate1D(new[] { frame });
            using MemoryBuffer1D<RayOutcome, Stride1D.Dense> outcomeBuffer = accelerator.Allocate1D<RayOutcome>(batch);
            for (long first = 0; first < rays; first += batch)
            {
                if (options.Cancellation.IsCancellationRequested) break;
                int n = (int)Math.Min(batch, rays - first);
                using (new PerfScope(stats, "trace"))
                {
                    kernel(n, frameBuffer.View, outcomeBuffer.View, first);
                    accelerator.Synchronize();
                    outcomeBuffer.View.SubView(0, n).AsContiguous().CopyToCPU(outcomes.AsSpan(0, n));
                }
                using (new PerfScope(stats, "shade"))
                    for (int i = 0; i < n; i++)
                    {
                        long ray = first + i;
                        shading.Add((int)(ray / frame.Samples), frame.Sample0 + (int)(ray % frame.Samples), outcomes[i].ToTransportResult(), ref counters);
                    }
                done = first + n;
                options.Progress?.Report(new RenderProgress((int)(done / frame.Samples / film.Width), film.Height));
            }
            stats.Add(counters);
            // Nothing to hit: the kernel ran each ray to its end, which is the whole of Pass-2 (no segment to test).
            stats.AddPass2Split(done, 0);
            // Cancelled (Ctrl-C): the rows whose every sample was shaded, as the CPU backends keep the rows they finished.
            shading.Resolve((int)(done / frame.Samples / film.Width));
        }

        /// <summary>
        /// A metric scene with geometry, band by band: Pass-1 and Pass-2 on the device (<see cref="GeodesicHitKernel{TMetric, TIntegrator}"/>:
        /// each segment tested as it is produced, the ray stopped at its first hit), the rays it routes to the host (curved-hit
        /// refinement) traced again recording their chains for the CPU's own deferred Pass-2 over the same (scalar-state,
        /// bit-identical) transport, and every ray shaded on the host by the CPU's band renderer.
        /// </summary>
        private void WithGeometry<TMetric, TIntegrator>(GeodesicFrame<TMetric, TIntegrator> frame)
            where TMetric : unmanaged, IMetricField where TIntegrator : unmanaged, IIntegrator<RayState4>
        {
            var bands = new BandRenderer<GeodesicTransport<TMetric, TIntegrator>, GeodesicSegmentStart, BVHGeometryQueryProvider>(
                snapshot, frame.Transport, new BVHGeometryQueryProvider(snapshot), film, options.MaxSegmentsPerRay, deferPass2: true);
            int raysPerRow = film.Width * frame.Samples;
            int rowsPerBand = Math.Max(1, backend.GrinBatchRays / raysPerRow);
            using var geometryBuffers = new DeviceBuffers();
            DeviceGeometry geometry = DeviceGeometryBuilder.Upload(backend.Device.Accelerator, snapshot, geometryBuffers);
            var policy = DeviceRefinePolicy.Of(RefinePolicy.Of(snapshot, frame.Transport.CanRetrace));
            using var hitLauncher = new GeodesicHitLauncher<TMetric, TIntegrator>(backend.Device, frame, geometry, policy);
            using var launcher = new GeodesicChainLauncher<TMetric, TIntegrator>(backend.Device, frame);
            var chains = new DeviceChainSource<GeodesicSegmentStart, RayOutcome, GeodesicChainLauncher<TMetric, TIntegrator>>(launcher, film.Width,
                frame.Samples, Math.Min(backend.GrinSlotsPerRay, options.MaxSegmentsPerRay), options.MaxSegmentsPerRay);
            var source = new DeviceHitSource<GeodesicSegmentStart, RayOutcome, GeodesicHitLauncher<TMetric, TIntegrator>, GeodesicChainLauncher<TMetric, TIntegrator>>(
                hitLauncher, chains, film.Width, frame.Samples);
            DeviceBandLoop.Run(bands, source, y0 => hitLauncher.FirstRay = launcher.FirstRay = (long)y0 * raysPerRow, film, frame.Sample0, frame.Samples,
                rowsPerBand, options, stats);
        }
    }
}
