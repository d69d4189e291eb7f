using System;
using ILGPU.Runtime;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>
/// One band's chains, traced on the device and handed to the CPU's deferred band renderer (<see cref="IChainSource{TStart}"/>):
/// every ray traced with <c>slots</c> segment slots, then the rays that needed more traced again with as many as the longest
/// of them (each ray's transport is deterministic, so the second trace is the same ray).
/// </summary>
public sealed class DeviceChainSource<TStart, TOutcome, TLauncher>(TLauncher launcher, int width, int samples, int slots, int maxSegmentsPerRay)
    : IChainSource<TStart>
    where TStart : unmanaged where TOutcome : unmanaged, IChainOutcome where TLauncher : IChainLauncher<TStart, TOutcome>
{
    private readonly Downloaded _main = new(), _overflow = new();
    private int[] _overflowIndex = [];
    private int _row0;

    /// <summary>Traces the <paramref name="rays"/> rays of the band starting at row <paramref name="row0"/> (ray = row·width·samples + px·samples + sample).</summary>
    public void Trace(int row0, int rays)
    {
        _row0 = row0;
        int[] all = new int[rays];
        for (int i = 0; i < rays; i++) all[i] = i;
        _main.Run(launcher, all, slots);
        if (_overflowIndex.Length < rays) _overflowIndex = new int[rays];
        int longest = 0, n = 0;
        for (int i = 0; i < rays; i++)
        {
            int segments = _main.Outcomes[i].SegmentCount;
            _overflowIndex[i] = segments > slots ? n++ : -1;
            longest = Math.Max(longest, segments);
        }
        if (n == 0) return;
        int[] again = new int[n];
        for (int i = 0; i < rays; i++) if (_overflowIndex[i] >= 0) again[_overflowIndex[i]] = i;
        _overflow.Run(launcher, again, Math.Min(longest, maxSegmentsPerRay));
    }

    public bool Append(int px, int py, int sample, SegmentChainBuffer<TStart> buffer, out TransportResult result, out double weight)
    {
        int ray = ((py - _row0) * width + px) * samples + sample;
        int again = _overflowIndex[ray];
        Downloaded from = again >= 0 ? _overflow : _main;
        int slot = again >= 0 ? again : ray;
        result = from.Outcomes[slot].ToTransportResult();
        long first = (long)slot * from.Slots;
        for (int j = 0; j < result.Segments; j++) buffer.Add(in from.Segments[first + j], in from.Starts[first + j], from.Steps[first + j]);
        weight = 1; // the box filter's weight (the only filter the GPU backend accepts)
        return true;
    }

    /// <summary>One launch over a list of band rays, its outcomes and chains downloaded.</summary>
    private sealed class Downloaded
    {
        public TOutcome[] Outcomes = [];
        public RaySeg[] Segments = [];
        public TStart[] Starts = [];
        public int[] Steps = [];
        public int Slots;

        public void Run(TLauncher launcher, int[] rays, int slots)
        {
            Accelerator a = launcher.Accelerator;
            int n = rays.Length;
            long entries = (long)n * slots;
            Slots = slots;
            if (Outcomes.Length < n) Outcomes = new TOutcome[n];
            if (Segments.LongLength < entries) { Segments = new RaySeg[entries]; Starts = new TStart[entries]; Steps = new int[entries]; }
            using var rayBuffer = a.Allocate1D(rays);
            using var outcomes = a.Allocate1D<TOutcome>(n);
            using var segments = a.Allocate1D<RaySeg>(entries);
            using var starts = a.Allocate1D<TStart>(entries);
            using var steps = a.Allocate1D<int>(entries);
            launcher.Launch(rayBuffer.View, slots, new DeviceChains<TStart> { Segments = segments.View, Starts = starts.View, Steps = steps.View }, outcomes.View);
            outcomes.View.AsContiguous().CopyToCPU(Outcomes.AsSpan(0, n));
            segments.View.AsContiguous().CopyToCPU(Segments.AsSpan(0, (int)entries));
            starts.View.AsContiguous().CopyToCPU(Starts.AsSpan(0, (int)entries));
            steps.View.AsContiguous().CopyToCPU(Steps.AsSpan(0, (int)entries));
        }
    }
}
