using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Bands whose rays were mostly searched elsewhere (<see cref="ISearchedRaySource{TStart}"/>).</summary>
public sealed partial class BandRenderer<TTransport, TStart, TGeometry>
{
    /// <summary>
    /// As <see cref="Pass1From"/>, for a source that ran Pass-2 itself on most rays: those are kept as searched and shaded by
    /// <see cref="Pass2"/> in their place in pixel and sample order, the rest (chains) searched there as
    /// <see cref="Pass1From"/>'s are. Refinement budgets run along each row through both kinds in that order, as in a
    /// streaming render. Returns how many rays the source searched.
    /// </summary>
    /// <exception cref="System.InvalidOperationException">The renderer streams Pass-2 inside Pass-1 (made without <c>deferPass2</c>).</exception>
    public long Pass1FromSearched<TSource>(int slot, int y0, int rows, int sample0, int samples, ref TSource source) where TSource : ISearchedRaySource<TStart>
    {
        if (!_deferPass2) throw new System.InvalidOperationException("rays searched elsewhere need a deferred renderer (deferPass2: true), whose Pass-2 runs after Pass-1");
        rows = System.Math.Min(rows, _film.Height - y0);
        int raysPerRow = _film.Width * samples;
        BandSlot b = Slot(slot, rows, raysPerRow);
        b.Y0 = y0; b.Rows = rows; b.Sample0 = sample0; b.Samples = samples;
        b.EnsureSearched(rows, raysPerRow);
        long searched = 0;
        for (int r = 0; r < rows; r++)
        {
            SegmentChainBuffer<TStart> buffer = b.Buffers[r];
            SearchedHit?[] hits = b.SearchedRows[r];
            buffer.Clear();
            for (int px = 0; px < _film.Width; px++)
            for (int k = 0; k < samples; k++)
            {
                int i = px * samples + k, start = buffer.Count;
                if (source.TrySearched(px, y0 + r, sample0 + k, out TransportResult result, out double weight, out SearchedHit hit))
                {
                    hits[i] = hit;
                    b.Records[r][i] = new RayRecord { Start = start, Count = 0, Result = result, Weight = weight };
                    searched++;
                    continue;
                }
                hits[i] = null;
                bool traced = source.Append(px, y0 + r, sample0 + k, buffer, out result, out weight);
                b.Records[r][i] = traced
                    ? new RayRecord { Start = start, Count = buffer.Count - start, Result = result, Weight = weight }
                    : new RayRecord { Start = start, Count = 0, Result = new TransportResult { Termination = TerminationCode.NoRay } };
            }
        }
        return searched;
    }

    /// <summary>Shades a ray searched at its source as <see cref="ShadeBufferedRow"/> shades one it searched itself.</summary>
    private void FinishSearched(int px, int py, int s, in RayRecord rec, in SearchedHit h, ref RefineTally tally, ref RowCounters counters)
    {
        var search = new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, tally)
        {
            Hit = h.Hit, HitInfo = h.HitInfo, HitDirection = h.HitDirection, HitPieceStart = h.HitPieceStart, PathToHit = h.PathToHit,
            HitSegment = h.HitSegment, HitSteps = h.HitSteps, HitUniverse = h.HitUniverse, Candidates = h.Candidates,
        };
        if (typeof(TStart) == typeof(RayState3))
        {
            RayState3 pieceState = h.HitPieceRay;
            search.HitPieceState = System.Runtime.CompilerServices.Unsafe.As<RayState3, TStart>(ref pieceState);
        }
        // The device's rays take no footprints (the GPU backend refuses them): no sky neighbours.
        Finish(px, py, s, rec.Weight, in rec.Result, ref search, default, ref counters, null, null);
        tally = search.Tally;
    }
}
