using System;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>
/// One band's rays with Pass-2 on the device (<see cref="ISearchedRaySource{TStart}"/>): every ray traced by the hit kernel,
/// which stops it at its first hit; the rays it hands to the host (a segment the CPU would refine) are traced again by the
/// chain kernel, whose chains the CPU's deferred Pass-2 searches with curved-hit refinement. Device memory and host buffers
/// are those of one band (O(band rays), chains for the routed rays only).
/// </summary>
public sealed class DeviceHitSource<TStart, TOutcome, THits, TChains>(THits hits, DeviceChainSource<TStart, TOutcome, TChains> chains, int width, int samples)
    : ISearchedRaySource<TStart>
    where TStart : unmanaged where TOutcome : unmanaged, IChainOutcome
    where THits : IHitLauncher<TStart, TOutcome> where TChains : IChainLauncher<TStart, TOutcome>
{
    private TOutcome[] _outcomes = [];
    private DeviceHit<TStart>[] _hits = [];
    private int _row0;

    /// <summary>Rays of the last band the device searched, and those it handed to the host.</summary>
    public long DeviceRays { get; private set; }

    /// <inheritdoc cref="DeviceRays"/>
    public long HostRays { get; private set; }

    /// <summary>Traces the <paramref name="rays"/> rays of the band starting at row <paramref name="row0"/> (ray = row·width·samples + px·samples + sample).</summary>
    public void Trace(int row0, int rays)
    {
        _row0 = row0;
        Accelerator a = hits.Accelerator;
        if (_outcomes.Length < rays) { _outcomes = new TOutcome[rays]; _hits = new DeviceHit<TStart>[rays]; }
        using (var outcomes = a.Allocate1D<TOutcome>(rays))
        using (var found = a.Allocate1D<DeviceHit<TStart>>(rays))
        {
            hits.Launch(rays, outcomes.View, found.View);
            outcomes.View.AsContiguous().CopyToCPU(_outcomes.AsSpan(0, rays));
            found.View.AsContiguous().CopyToCPU(_hits.AsSpan(0, rays));
        }
        int routed = 0;
        for (int i = 0; i < rays; i++) if (_hits[i].NeedsHost != 0) routed++;
        int[] again = new int[routed];
        for (int i = 0, n = 0; i < rays; i++) if (_hits[i].NeedsHost != 0) again[n++] = i;
        chains.Trace(row0, rays, again);
        DeviceRays = rays - routed;
        HostRays = routed;
    }

    public bool TrySearched(int px, int py, int sample, out TransportResult result, out double weight, out SearchedHit hit)
    {
        int ray = ((py - _row0) * width + px) * samples + sample;
        weight = 1; // the box filter's weight (the only filter the GPU backend accepts)
        ref readonly DeviceHit<TStart> d = ref _hits[ray];
        if (d.NeedsHost != 0) { result = default; hit = default; return false; }
        result = _outcomes[ray].ToTransportResult();
        hit = d.ToSearchedHit();
        return true;
    }

    public bool Append(int px, int py, int sample, SegmentChainBuffer<TStart> buffer, out TransportResult result, out double weight) =>
        chains.Append(px, py, sample, buffer, out result, out weight);
}
