using System;
using System.Threading.Tasks;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>What one band of rows did (guard exits and budgets read this).</summary>
public readonly record struct BandResult(int Rows, long Rays, long Segments, long Candidates, long Hits, double Milliseconds);

/// <summary>
/// Renders bands of rows for one concrete transport and geometry provider: Pass-1 integrates every ray of
/// the band into per-row segment chains (parallel over rows); Pass-2 runs the geometry queries and shading,
/// in parallel or — for host physics engines that are not thread-safe — serially on the calling thread.
/// Each row is written by exactly one worker and samples are added in sample order, so results do not
/// depend on threads, band sizes or how samples are split across calls.
/// </summary>
public sealed class BandRenderer<TTransport, TGeometry> : IBandRenderer
    where TTransport : struct, IRayTransport
    where TGeometry : struct, IGeometryQueryProvider
{
    private readonly SceneSnapshot _snapshot;
    private readonly TTransport _transport;
    private readonly TGeometry _geometry;
    private readonly FilmBuffer _film;
    private readonly PinholeCamera _camera;
    private readonly Background _background;
    private readonly int _maxSegmentsPerRay;
    private readonly double _tau;
    private readonly bool _refine;
    private readonly int _pixelBudget;
    private readonly long _rowBudget;
    private readonly object _slotGate = new();
    private readonly System.Collections.Generic.Dictionary<int, BandSlot> _slots = new();

    /// <summary>Optional recorder of chosen pixels' chains and hits (charter §12 DebugOverlayBus).</summary>
    public DebugOverlayBus? Overlay { get; init; }

    public BandRenderer(SceneSnapshot snapshot, TTransport transport, TGeometry geometry, FilmBuffer film, int maxSegmentsPerRay)
    {
        _snapshot = snapshot; _transport = transport; _geometry = geometry; _film = film;
        _camera = new PinholeCamera(snapshot.Camera);
        _background = new Background(snapshot.Background);
        _maxSegmentsPerRay = maxSegmentsPerRay;
        _tau = snapshot.Render.RefineRelativeTolerance * snapshot.SceneScale;
        _refine = _tau > 0 && transport.CanRetrace && snapshot.Render.RefinePixelBudget > 0 && snapshot.Render.RefineFrameBudgetPerPixel > 0;
        _pixelBudget = snapshot.Render.RefinePixelBudget;
        // The frame budget is split evenly over rows so that no row's share depends on how fast other rows ran.
        _rowBudget = (long)snapshot.Render.RefineFrameBudgetPerPixel * film.Width;
    }

    /// <summary>Curved-hit refinement tolerance τ in world units (0: refinement off).</summary>
    public double RefineTolerance => _refine ? _tau : 0;

    public FilmBuffer Film => _film;

    /// <summary>
    /// Adds samples [<paramref name="sample0"/>, sample0 + <paramref name="samples"/>) to rows
    /// [<paramref name="y0"/>, y0 + <paramref name="rows"/>): Pass-1 then Pass-2 in one call.
    /// </summary>
    public BandResult RenderBand(int y0, int rows, int sample0, int samples, int threads, bool serialPass2, RenderStats stats)
    {
        long start = System.Diagnostics.Stopwatch.GetTimestamp();
        Pass1(0, y0, rows, sample0, samples, threads, stats);
        BandResult r = Pass2(0, threads, serialPass2, stats);
        return r with { Milliseconds = System.Diagnostics.Stopwatch.GetElapsedTime(start).TotalMilliseconds };
    }

    /// <summary>Pass-1 of a band into buffer slot <paramref name="slot"/> (one slot per band in flight).</summary>
    public void Pass1(int slot, int y0, int rows, int sample0, int samples, int threads, RenderStats stats)
    {
        rows = Math.Min(rows, _film.Height - y0);
        BandSlot b = Slot(slot, rows, _film.Width * samples);
        b.Y0 = y0; b.Rows = rows; b.Sample0 = sample0; b.Samples = samples;
        var parallel = new ParallelOptions { MaxDegreeOfParallelism = Math.Max(1, threads) };
        using (new PerfScope(stats, "pass1"))
            Parallel.For(0, rows, parallel, r => Pass1Row(y0 + r, sample0, samples, b.Buffers[r], b.Records[r], ref b.Counters[r]));
    }

    /// <summary>Pass-2 of the band last integrated into <paramref name="slot"/>; merges its counters into <paramref name="stats"/>.</summary>
    public BandResult Pass2(int slot, int threads, bool serialPass2, RenderStats stats)
    {
        long start = System.Diagnostics.Stopwatch.GetTimestamp();
        BandSlot b;
        lock (_slotGate) b = _slots[slot];
        var parallel = new ParallelOptions { MaxDegreeOfParallelism = Math.Max(1, threads) };
        using (new PerfScope(stats, "pass2"))
        {
            if (serialPass2) for (int r = 0; r < b.Rows; r++) Pass2Row(b.Y0 + r, b.Sample0, b.Samples, b.Buffers[r], b.Records[r], ref b.Counters[r]);
            else Parallel.For(0, b.Rows, parallel, r => Pass2Row(b.Y0 + r, b.Sample0, b.Samples, b.Buffers[r], b.Records[r], ref b.Counters[r]));
        }
        long rays = 0, segments = 0, candidates = 0, hits = 0;
        for (int r = 0; r < b.Rows; r++)
        {
            ref RowCounters c = ref b.Counters[r];
            stats.Add(c);
            rays += c.Rays; segments += c.Segments; candidates += c.Candidates; hits += c.Hits;
            c = default;
        }
        if (b.Sample0 == 0) lock (_slotGate) _film.RowsDone = Math.Max(_film.RowsDone, b.Y0 + b.Rows);
        return new BandResult(b.Rows, rays, segments, candidates, hits, System.Diagnostics.Stopwatch.GetElapsedTime(start).TotalMilliseconds);
    }

    private BandSlot Slot(int slot, int rows, int raysPerRow)
    {
        BandSlot? b;
        lock (_slotGate)
        {
            if (!_slots.TryGetValue(slot, out b)) _slots[slot] = b = new BandSlot();
        }
        b.Ensure(rows, raysPerRow);
        return b;
    }

    /// <summary>Chain buffers, ray records and counters of one band in flight.</summary>
    private sealed class BandSlot
    {
        public SegmentChainBuffer[] Buffers = [];
        public RayRecord[][] Records = [];
        public RowCounters[] Counters = [];
        public int Y0, Rows, Sample0, Samples;

        public void Ensure(int rows, int raysPerRow)
        {
            if (Buffers.Length < rows) { Array.Resize(ref Buffers, rows); Array.Resize(ref Records, rows); Array.Resize(ref Counters, rows); }
            for (int i = 0; i < rows; i++)
            {
                Buffers[i] ??= new SegmentChainBuffer();
                if (Records[i] is null || Records[i].Length < raysPerRow) Records[i] = new RayRecord[raysPerRow];
                Counters[i] = default;
            }
        }
    }

    private void Pass1Row(int py, int sample0, int samples, SegmentChainBuffer buffer, RayRecord[] records, ref RowCounters counters)
    {
        buffer.Clear();
        int width = _film.Width;
        int spp = Math.Max(1, _snapshot.Camera.SamplesPerPixel);
        ulong seed = _snapshot.Render.Seed;
        for (int px = 0; px < width; px++)
        for (int k = 0; k < samples; k++)
        {
            int s = sample0 + k;
            double u = 0.5, v = 0.5;
            if (spp > 1)
            {
                ulong state = Hashing.PixelSeed(px, py, s, seed);
                u = Hashing.NextUnit(ref state);
                v = Hashing.NextUnit(ref state);
            }
            RayState3 ray = _camera.GenerateRay(px, py, u, v);
            var sink = new ChainSink(buffer, _maxSegmentsPerRay);
            int start = buffer.Count;
            TransportResult result = _transport.Advance(ray, ref sink, ref sink);
            records[px * samples + k] = new RayRecord { Start = start, Count = buffer.Count - start, Result = result };
            counters.Rays++;
            counters.Steps += result.Steps;
            counters.Segments += result.Segments;
            counters.RejectedSteps += result.RejectedSteps;
            counters.MaxConstraintDrift = Math.Max(counters.MaxConstraintDrift, result.MaxConstraintDrift);
            counters.MaxSegmentsPerRay = Math.Max(counters.MaxSegmentsPerRay, result.Segments);
        }
    }

    private void Pass2Row(int py, int sample0, int samples, SegmentChainBuffer buffer, RayRecord[] records, ref RowCounters counters)
    {
        int width = _film.Width;
        if (sample0 == 0)
        {
            _film.Refinement.ResetRow(py);
            Array.Clear(_film.RefinedSegments, py * width, width);
        }
        var refine = new RefineTally { RowLeft = _rowBudget - _film.Refinement.RefinedInRow(py) };
        for (int px = 0; px < width; px++)
        {
            int pixel = py * width + px;
            for (int k = 0; k < samples; k++)
            {
                ref RayRecord rec = ref records[px * samples + k];
                ReadOnlySpan<RaySeg> chain = buffer.Slice(rec.Start, rec.Count);
                ReadOnlySpan<RayState3> starts = buffer.Starts(rec.Start, rec.Count);
                refine.PixelLeft = _pixelBudget - _film.RefinedSegments[pixel];
                long before = refine.Refined;
                Double3 radiance = ShadeRay(chain, starts, rec.Result, out bool hit, out GeometryHit h, out Double3 normal, out double pathToHit,
                    out int hitSegment, ref counters, ref refine);
                _film.RefinedSegments[pixel] += (int)(refine.Refined - before);
                _film.AddSample(pixel, radiance);
                if (sample0 + k == 0)
                {
                    WriteAovs(pixel, rec.Result, hit, h, normal, pathToHit);
                    Overlay?.Offer(px, py, hit ? chain[..(hitSegment + 1)] : chain, hit, h.Position, normal);
                }
            }
        }
        _film.Refinement.AddRow(py, refine.Refined, refine.Fallbacks, refine.Unresolved, refine.SubChords, refine.Steps);
        _film.ResolveRow(py);
    }

    /// <summary>One row's refinement counts and remaining budgets (SoftGate).</summary>
    private struct RefineTally
    {
        public long RowLeft, PixelLeft, Refined, Fallbacks, Unresolved, SubChords, Steps;
    }

    private Double3 ShadeRay(ReadOnlySpan<RaySeg> chain, ReadOnlySpan<RayState3> starts, in TransportResult result, out bool hit, out GeometryHit h,
        out Double3 facingNormal, out double pathToHit, out int hitSegment, ref RowCounters counters, ref RefineTally refine)
    {
        double traveledA = 0;
        for (int j = 0; j < chain.Length; j++)
        {
            ref readonly RaySeg seg = ref chain[j];
            bool found = false;
            Double3 direction = seg.B - seg.A;
            h = default;
            pathToHit = -1;
            bool curved = _refine && seg.RadiusBound > _tau && _geometry.CapsuleTouchesSurface(seg);
            if (curved && refine.RowLeft > 0 && refine.PixelLeft > 0)
            {
                refine.RowLeft--; refine.PixelLeft--; refine.Refined++;
                found = CurvedHitRefiner<TTransport, TGeometry>.Refine(_transport, _geometry, _tau, starts[j], seg, traveledA, out var r);
                refine.SubChords += r.SubChords; refine.Unresolved += r.Unresolved; refine.Steps += r.Steps;
                if (found) { h = r.HitInfo; pathToHit = r.PathToHit; direction = r.HitPiece.B - r.HitPiece.A; }
            }
            else
            {
                if (curved) refine.Fallbacks++;
                found = _geometry.ClosestHit(seg, out h, out int candidates);
                counters.Candidates += candidates;
                if (found) pathToHit = traveledA + h.T * (seg.TraveledB - traveledA);
            }
            traveledA = seg.TraveledB;
            if (!found) continue;
            hitSegment = j;
            counters.Hits++;
            hit = true;
            return ShadeHit(ref h, direction, out facingNormal);
        }
        hitSegment = -1;
        hit = false; h = default; facingNormal = default; pathToHit = -1;
        switch (result.Termination)
        {
            case TerminationCode.Escaped: counters.Escaped++; return _background.Radiance(result.Final.Direction);
            case TerminationCode.MaxSteps: counters.MaxSteps++; return default;
            case TerminationCode.NumericalFailure: counters.Failures++; return default;
            default: return default;
        }
    }

    private Double3 ShadeHit(ref GeometryHit h, Double3 direction, out Double3 facingNormal)
    {
        facingNormal = Double3.Dot(h.Normal, direction) > 0 ? -h.Normal : h.Normal;
        int instance = h.InstanceIndex;
        int material = _snapshot.Instances.MaterialIndex[instance];
        if (h.PrimitiveId < 0)
            return SurfaceShading.Shade(_snapshot.Materials, material, _snapshot.Light, h.Position, facingNormal);
        var mesh = _snapshot.Meshes[_snapshot.Instances.MeshId[instance]].Mesh;
        MeshSurface surface = MeshSurface.At(mesh, _snapshot.Instances.LocalFromWorld[instance], h.PrimitiveId, h.U, h.V, facingNormal);
        facingNormal = surface.Normal;
        return SurfaceShading.Shade(_snapshot.Materials, material, _snapshot.Light, h.Position, surface.Normal, surface.HasUv, surface.Uv);
    }

    private void WriteAovs(int pixel, in TransportResult result, bool hit, in GeometryHit h, Double3 normal, double pathToHit)
    {
        _film.Termination[pixel] = (byte)(hit ? TerminationCode.Hit : result.Termination);
        _film.StepCount[pixel] = result.Steps;
        if (!hit) return;
        _film.HitDistance[pixel] = (float)pathToHit;
        _film.InstanceId[pixel] = h.InstanceIndex;
        _film.PrimitiveId[pixel] = h.PrimitiveId;
        if (h.PrimitiveId >= 0) { _film.Barycentrics[pixel * 2] = (float)h.U; _film.Barycentrics[pixel * 2 + 1] = (float)h.V; }
        _film.Normal[pixel * 3] = (float)normal.X; _film.Normal[pixel * 3 + 1] = (float)normal.Y; _film.Normal[pixel * 3 + 2] = (float)normal.Z;
    }
}
