using System;
using ILGPU.Runtime;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>
/// The chains of a band's rays that the device Pass-2 routed to the host, traced on the device and handed to the CPU's
/// deferred band renderer (<see cref="IChainSource{TStart}"/>): every ray asked for traced with <c>slots</c> segment slots,
/// then the rays that needed more traced again with as many as the longest of them (each ray's transport is deterministic,
/// so the second trace is the same ray).
/// </summary>
public sealed class DeviceChainSource<TStart, TOutcome, TLauncher>(TLauncher launcher, int width, int samples, int slots, int maxSegmentsPerRay)
    : IChainSource<TStart>
    where TStart : unmanaged where TOutcome : unmanaged, IChainOutcome where TLauncher : IChainLauncher<TStart, TOutcome>
{
    private readonly Downloaded _main = new(), _overflow = new();
    /// <summary>Per band ray: its slot in the main launch (−1: not traced) and in the overflow launch (−1: none).</summary>
    private int[] _mainSlot = [], _overflowSlot = [];
    private int _row0;

    /// <summary>
    /// Traces the band rays listed in <paramref name="only"/> (of the <paramref name="bandRays"/> of the band starting at row
    /// <paramref name="row0"/>; ray = row·width·samples + px·samples + sample); <see cref="Append"/> then serves those rays only.
    /// </summary>
    public void Trace(int row0, int bandRays, int[] only)
    {
        _row0 = row0;
        if (_mainSlot.Length < bandRays) { _mainSlot = new int[bandRays]; _overflowSlot = new int[bandRays]; }
        Array.Fill(_mainSlot, -1, 0, bandRays);
        Array.Fill(_overflowSlot, -1, 0, bandRays);
        if (only.Length == 0) return;
        _main.Run(launcher, only, slots);
        int longest = 0, n = 0;
        for (int i = 0; i < only.Length; i++)
        {
            _mainSlot[only[i]] = i;
            int segments = _main.Outcomes[i].SegmentCount;
            if (segments > slots) _overflowSlot[only[i]] = n++;
            longest = Math.Max(longest, segments);
        }
        if (n == 0) return;
        int[] again = new int[n];
        foreach (int ray in only) if (_overflowSlot[ray] >= 0) again[_overflowSlot[ray]] = ray;
        _overflow.Run(launcher, again, Math.Min(longest, maxSegmentsPerRay));
    }

    public bool Append(int px, int py, int sample, SegmentChainBuffer<TStart> buffer, out TransportResult result, out double weight)
    {
        int ray = ((py - _row0) * width + px) * samples + sample;
        int again = _overflowSlot[ray];
        if (_mainSlot[ray] < 0) throw new InvalidOperationException($"band ray {ray} was not traced into a chain");
        Downloaded from = again >= 0 ? _overflow : _main;
        int slot = again >= 0 ? again : _mainSlot[ray];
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
