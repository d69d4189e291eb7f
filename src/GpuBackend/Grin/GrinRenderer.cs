using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// A GRIN frame: Pass-1 of every camera ray on the device (<see cref="GrinKernel{TIntegrator}"/>), band by band, and the
/// chains handed to the CPU's own deferred band renderer, whose Pass-2 (first hit along the chain with curved-hit
/// refinement, surface shading, shadows and specular paths, AOVs) runs on the host exactly as in a deferred CPU render.
/// </summary>
internal sealed class GrinRenderer<TIntegrator>(GpuDevice device, SceneSnapshot snapshot, GrinRayTransport<FieldSystem, TIntegrator> transport,
    RenderOptions options, RenderStats stats, int batchRays, int slotsPerRay)
    where TIntegrator : unmanaged, IIntegrator<GrinState>
{
    private GpuDevice Device => device;

    private delegate void TraceKernel(Index1D index, GrinFrame frame, ArrayView<int> rays, GrinChains chains, int slots, ArrayView<GrinOutcome> results);

    public FilmBuffer Render()
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        var bands = new BandRenderer<GrinRayTransport<FieldSystem, TIntegrator>, RayState3, BVHGeometryQueryProvider>(
            snapshot, transport, new BVHGeometryQueryProvider(snapshot), film, options.MaxSegmentsPerRay, deferPass2: true);
        using var owner = new DeviceBuffers();
        GrinFrame frame = GrinFrameBuilder.Build(device.Accelerator, snapshot, in transport, options.MaxSegmentsPerRay, owner);
        int spp = frame.SamplesPerPixel, raysPerRow = film.Width * spp;
        int rowsPerBand = Math.Max(1, batchRays / raysPerRow);
        var chains = new BandChains(this, frame, Math.Min(slotsPerRay, options.MaxSegmentsPerRay));
        frame.Samples = spp;
        for (int y0 = 0; y0 < film.Height; y0 += rowsPerBand)
        {
            if (options.Cancellation.IsCancellationRequested) break;
            int rows = Math.Min(rowsPerBand, film.Height - y0);
            frame.Row0 = y0;
            using (new PerfScope(stats, "trace")) chains.Trace(frame, rows * raysPerRow);
            bands.Pass1From(0, y0, rows, 0, spp, ref chains);
            bands.Pass2(0, options.Threads, false, stats);
            options.Progress?.Report(new RenderProgress(film.RowsDone, film.Height));
        }
        return film;
    }

    private TraceKernel Kernel() =>
        (TraceKernel)device.Kernels.GetOrAdd(typeof(GrinKernel<TIntegrator>), _ =>
        {
            var k = device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, GrinFrame, ArrayView<int>, GrinChains, int, ArrayView<GrinOutcome>>(
                GrinKernel<TIntegrator>.Trace);
            return new TraceKernel((i, f, r, c, s, o) => k(i, f, r, c, s, o));
        });

    /// <summary>
    /// One band's chains on the host: every ray traced with <c>slots</c> segment slots, then the rays that needed more traced
    /// again with as many as the longest of them (each ray's transport is deterministic, so the retrace is the same ray).
    /// </summary>
    private sealed class BandChains(GrinRenderer<TIntegrator> owner, GrinFrame frame, int slots) : IChainSource<RayState3>
    {
        private Launch _main = new(), _overflow = new();
        private int[] _overflowIndex = [];
        private int _raysPerRow, _samples;

        public void Trace(GrinFrame f, int rays)
        {
            frame = f; _samples = f.Samples; _raysPerRow = f.Width * f.Samples;
            int[] all = new int[rays];
            for (int i = 0; i < rays; i++) all[i] = i;
            _main.Run(owner, frame, all, slots);
            if (_overflowIndex.Length < rays) _overflowIndex = new int[rays];
            int longest = 0, n = 0;
            for (int i = 0; i < rays; i++)
            {
                int segments = _main.Results[i].Segments;
                _overflowIndex[i] = segments > slots ? n++ : -1;
                longest = Math.Max(longest, segments);
            }
            if (n == 0) return;
            int[] again = new int[n];
            for (int i = 0; i < rays; i++) if (_overflowIndex[i] >= 0) again[_overflowIndex[i]] = i;
            _overflow.Run(owner, frame, again, Math.Min(longest, frame.MaxSegmentsPerRay));
        }

        public bool Append(int px, int py, int sample, SegmentChainBuffer<RayState3> buffer, out TransportResult result, out double weight)
        {
            int ray = (py - frame.Row0) * _raysPerRow + px * _samples + sample;
            int again = _overflowIndex[ray];
            Launch from = again >= 0 ? _overflow : _main;
            int slot = again >= 0 ? again : ray;
            result = from.Results[slot].ToTransportResult();
            long first = (long)slot * from.Slots;
            for (int j = 0; j < result.Segments; j++) buffer.Add(in from.Segments[first + j], in from.Starts[first + j], from.Steps[first + j]);
            weight = 1; // the box filter's weight (the only filter the GPU backend accepts)
            return true;
        }
    }

    /// <summary>One kernel launch over a list of band rays and its results, downloaded.</summary>
    private sealed class Launch
    {
        public GrinOutcome[] Results = [];
        public RaySeg[] Segments = [];
        public RayState3[] Starts = [];
        public int[] Steps = [];
        public int Slots;

        public void Run(GrinRenderer<TIntegrator> owner, GrinFrame frame, int[] rays, int slots)
        {
            Accelerator a = owner.Device.Accelerator;
            int n = rays.Length;
            long entries = (long)n * slots;
            Slots = slots;
            if (Results.Length < n) Results = new GrinOutcome[n];
            if (Segments.LongLength < entries) { Segments = new RaySeg[entries]; Starts = new RayState3[entries]; Steps = new int[entries]; }
            using var rayBuffer = a.Allocate1D(rays);
            using var results = a.Allocate1D<GrinOutcome>(n);
            using var segments = a.Allocate1D<RaySeg>(entries);
            using var starts = a.Allocate1D<RayState3>(entries);
            using var steps = a.Allocate1D<int>(entries);
            var chains = new GrinChains { Segments = segments.View, Starts = starts.View, Steps = steps.View };
            owner.Kernel()(n, frame, rayBuffer.View, chains, slots, results.View);
            a.Synchronize();
            results.View.AsContiguous().CopyToCPU(Results.AsSpan(0, n));
            segments.View.AsContiguous().CopyToCPU(Segments.AsSpan(0, (int)entries));
            starts.View.AsContiguous().CopyToCPU(Starts.AsSpan(0, (int)entries));
            steps.View.AsContiguous().CopyToCPU(Steps.AsSpan(0, (int)entries));
        }
    }
}
