using System;
using System.Collections.Generic;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Threading.Tasks;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film.Footprints;
using XPrimeRay.RendererCore.Film.Relativistic;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Film;

/// <summary>What one band of rows did (guard exits and budgets read this).</summary>
public readonly record struct BandResult(int Rows, long Rays, long Segments, long Candidates, long Hits, double Milliseconds);

/// <summary>
/// Renders bands of rows for one concrete transport (any tier) and geometry provider. Pass-1 integrates every ray of
/// the band (parallel over rows); Pass-2 tests each ray's segments against the geometry in path order
/// (<see cref="RayHitSearch{TTransport, TStart, TGeometry}"/>) and shades the first hit, or what the ray ended in:
/// the disk with its g, the sky of its universe shifted by g, black for a horizon. With a thread-safe provider Pass-2
/// runs inside Pass-1 on each segment as it is produced, so no chain is ever stored and rays stop at their first hit;
/// with <c>deferPass2</c> (host physics engines that are not thread-safe) the band's chains are buffered and Pass-2
/// runs afterwards, serially or in parallel. Each row is written by exactly one worker and samples are added in
/// sample order, so results do not depend on threads, band sizes, how samples are split across calls, or whether
/// Pass-2 was deferred. Rays come from the scene camera's model (<see cref="FilmCamera"/>) at low-discrepancy film and
/// lens points (<see cref="SampleSequence"/>) placed by the reconstruction filter (<see cref="FilterSampler"/>); with
/// adaptive sampling a pixel stops once its own samples meet the noise target.
/// </summary>
public sealed partial class BandRenderer<TTransport, TStart, TGeometry> : IBandRenderer
    where TTransport : struct, IRayTransport<TStart>
    where TStart : struct
    where TGeometry : struct, IGeometryQueryProvider
{
    private readonly SceneSnapshot _snapshot;
    private readonly TTransport _transport;
    private readonly TGeometry _geometry;
    private readonly FilmBuffer _film;
    private readonly FilmCamera _camera;
    private readonly FilterSampler _filter;
    private readonly AdaptiveSampling _adaptive;
    private readonly Background _sky, _farSky;
    /// <summary>Each universe's sky in a scene of several (null otherwise: the scene's sky and a wormhole metric's far sky).</summary>
    private readonly Background[]? _skies;
    private readonly RelativisticShading _shading;
    private readonly Double3 _diskAxis;
    private readonly bool _deferPass2;
    private readonly int _maxSegmentsPerRay;
    private readonly RefinePolicy _refine;
    private readonly long _rowBudget;
    private readonly SurfacePaths<TTransport, TStart, TGeometry> _paths;
    /// <summary>Whether camera rays trace their ray bundle where a lookup uses it (render.footprints, on by default), and the box side a sample stands for.</summary>
    private readonly bool _footprints;
    private readonly double _footprintScale;
    /// <summary>
    /// Whether sky bundles take their first neighbours from the rays of the pixel on the left and the pixel below (one
    /// sample per pixel and no lens sample: <see cref="SkyNeighbour"/>); rows are then shaded in runs, bottom row first.
    /// </summary>
    private readonly bool _skyNeighbours;
    /// <summary>The lane-parallel form of a GRIN transport (<see cref="GrinLanesApply"/>), and whether the transport has one.</summary>
    private readonly GrinLaneTransport _grinLanes;
    private readonly bool _hasGrinLanes;
    /// <summary>Whether lane-parallel rows may run at all (<see cref="RayLaneSwitch"/>).</summary>
    private readonly bool _laneSwitch;
    /// <summary>Whether every ray of the transport is one straight segment (<see cref="StraightFlight"/>), and that flight.</summary>
    private readonly bool _fliesStraight;
    private readonly StraightFlight _flight;
    private readonly object _slotGate = new();
    private readonly Dictionary<int, BandSlot> _slots = new();

    /// <summary>Optional recorder of chosen pixels' chains and hits (charter §12 DebugOverlayBus).</summary>
    public DebugOverlayBus? Overlay { get; init; }

    /// <summary>The far mouths' films that colour composited rays (<see cref="TerminationCode.Composited"/>); null: none are.</summary>
    public ThroatComposite? Composite { get; init; }

    /// <summary>
    /// A renderer of <paramref name="film"/>'s bands. With <paramref name="deferPass2"/> each band's chains are buffered and
    /// Pass-2 runs in <see cref="Pass2"/> (a geometry provider that must be called from one thread); otherwise Pass-2 runs
    /// per segment inside Pass-1.
    /// </summary>
    /// <exception cref="ArgumentException">The camera model lacks a setting it needs (<see cref="FilmCamera.Problem"/>).</exception>
    /// <exception cref="NotSupportedException">Adaptive sampling with a deferred Pass-2.</exception>
    public BandRenderer(SceneSnapshot snapshot, TTransport transport, TGeometry geometry, FilmBuffer film, int maxSegmentsPerRay, bool deferPass2 = false)
    {
        _snapshot = snapshot; _transport = transport; _geometry = geometry; _film = film; _deferPass2 = deferPass2;
        _camera = new FilmCamera(snapshot.Camera);
        _filter = new FilterSampler(snapshot.Camera.Filter);
        _adaptive = snapshot.Camera.Adaptive;
        // A pixel's stopping test needs its shaded samples as they are taken, which a deferred Pass-2 shades later.
        if (_adaptive.Enabled && deferPass2)
            throw new NotSupportedException("adaptive sampling (camera.adaptive) needs the core backend, whose Pass-2 shades each sample as it is traced; "
                + "render with --backend core or remove camera.adaptive");
        // A signed filter's sample weight is its sign; the film divides by the sign's mean to stay unbiased.
        if (_adaptive.Enabled) film.TrackVariance();
        film.WeightMean = snapshot.Camera.SamplesPerPixel > 1 ? _filter.SignMean1D * _filter.SignMean1D : 1;
        _sky = new Background(snapshot.Background);
        _farSky = snapshot.Metric?.FarBackground is { } far ? new Background(far) : _sky;
        if (snapshot.Atlas is { } atlas)
        {
            _skies = new Background[atlas.UniverseCount];
            for (int u = 0; u < _skies.Length; u++) _skies[u] = u == 0 ? _sky : new Background(atlas.Universe(snapshot, u).Background);
        }
        _shading = new RelativisticShading(snapshot.Metric?.Disk, snapshot.Metric?.Redshift ?? false, snapshot.Metric?.Placement ?? Affine3.Identity);
        _diskAxis = snapshot.Metric is { } m ? m.Placement.TransformVector(Double3.UnitZ) : Double3.UnitZ;
        _maxSegmentsPerRay = maxSegmentsPerRay;
        _refine = RefinePolicy.Of(snapshot, transport.CanRetrace);
        // The frame budget is split evenly over rows so that no row's share depends on how fast other rows ran.
        _rowBudget = (long)_refine.FrameBudgetPerPixel * film.Width;
        _paths = new SurfacePaths<TTransport, TStart, TGeometry>(snapshot, transport, geometry, _sky, _refine, maxSegmentsPerRay);
        _footprints = snapshot.Render.Footprints ?? true;
        _fliesStraight = transport is IStraightFlightTransport straight && straight.TryStraightFlight(out _flight);
        // Above one sample a sample stands for a half-pixel box (a quarter of the pixel, as at 4 spp) whatever the count,
        // so a pixel's samples do not depend on the frame's spp (progressive passes add the samples of a larger frame).
        _footprintScale = snapshot.Camera.SamplesPerPixel > 1 ? 0.5 : 1;
        _skyNeighbours = _footprints && snapshot.Camera.SamplesPerPixel == 1 && !_camera.UsesLens;
        _laneSwitch = RayLaneSwitch.Enabled;
        _hasGrinLanes = GrinLaneTransport.TryCreate(in transport, out _grinLanes, out _);
    }

    /// <summary>Stats stage of a streaming renderer's Pass-1, which runs Pass-2 on each segment as it is produced.</summary>
    public const string TraceStage = "trace";

    /// <summary>Curved-hit refinement tolerance τ in world units (0: refinement off).</summary>
    public double RefineTolerance => _refine.Enabled ? _refine.Tau : 0;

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

    /// <summary>
    /// Rows 0..<paramref name="rows"/>−1 on at most <paramref name="threads"/> threads. One thread runs them on the calling
    /// thread: <c>Parallel.For</c> queues thread-pool work even when limited to one, and <c>--threads 1</c> means one thread.
    /// </summary>
    private static void ForRows(int rows, int threads, Action<int> row)
    {
        if (threads <= 1) for (int r = 0; r < rows; r++) row(r);
        else Parallel.For(0, rows, new ParallelOptions { MaxDegreeOfParallelism = threads }, row);
    }

    /// <summary>Rows one worker shades in turn, bottom row first, each reading the escaped rays of the row below it (<see cref="SkyNeighbour"/>).</summary>
    private const int RunRows = 8;

    /// <summary>Shades row <c>r</c> of a band; <c>below</c> holds the escaped rays of the row under it (null: not shaded in this run), <c>here</c> receives the row's own.</summary>
    private delegate void RowWork(int r, SkyNeighbour[]? below, SkyNeighbour[]? here);

    [ThreadStatic] private static SkyNeighbour[]? _runRowA, _runRowB;

    /// <summary>
    /// As <see cref="ForRows"/>; with sky neighbours in runs of <see cref="RunRows"/> rows, each run on one worker from its
    /// last row up. A run's bottom row traces the neighbours below it, so what a row shows never depends on the runs.
    /// </summary>
    private void ForRowRuns(int rows, int threads, RowWork work)
    {
        if (!_skyNeighbours) { ForRows(rows, threads, r => work(r, null, null)); return; }
        int width = _film.Width;
        ForRows((rows + RunRows - 1) / RunRows, threads, u =>
        {
            if (_runRowA is null || _runRowA.Length < width) { _runRowA = new SkyNeighbour[width]; _runRowB = new SkyNeighbour[width]; }
            SkyNeighbour[]? below = null;
            for (int r = Math.Min(rows, (u + 1) * RunRows) - 1; r >= u * RunRows; r--)
            {
                SkyNeighbour[] here = ReferenceEquals(below, _runRowA) ? _runRowB! : _runRowA;
                work(r, below, here);
                below = here;
            }
        });
    }

    /// <summary>Pass-1 of a band into buffer slot <paramref name="slot"/> (one slot per band in flight).</summary>
    public void Pass1(int slot, int y0, int rows, int sample0, int samples, int threads, RenderStats stats)
    {
        rows = Math.Min(rows, _film.Height - y0);
        bool lanes = LanesApply, grinLanes = GrinLanesApply;
        BandSlot b = Slot(slot, rows, _deferPass2 ? _film.Width * samples : 0);
        b.Y0 = y0; b.Rows = rows; b.Sample0 = sample0; b.Samples = samples;
        // Stage names say what ran: "trace" is integration and geometry fused, "pass1"/"pass2" the deferred passes.
        using (new PerfScope(stats, _deferPass2 ? "pass1" : TraceStage))
        {
            if (_deferPass2) ForRows(rows, threads, r => BufferRow(y0 + r, sample0, samples, b.Buffers[r], b.Records[r]));
            else if (lanes) ForRowRuns(rows, threads, (r, below, here) => LaneRow(y0 + r, sample0, samples, ref b.Counters[r], below, here));
            else if (grinLanes) ForRowRuns(rows, threads, (r, below, here) => GrinLaneRow(y0 + r, sample0, samples, ref b.Counters[r], below, here));
            else ForRowRuns(rows, threads, (r, below, here) => StreamRow(y0 + r, sample0, samples, ref b.Counters[r], below, here));
        }
    }

    /// <summary>
    /// Pass-2 of the band last integrated into <paramref name="slot"/> (for a deferred renderer; a streaming one did it in
    /// Pass-1); merges its counters into <paramref name="stats"/>.
    /// </summary>
    public BandResult Pass2(int slot, int threads, bool serialPass2, RenderStats stats)
    {
        long start = System.Diagnostics.Stopwatch.GetTimestamp();
        BandSlot b;
        lock (_slotGate) b = _slots[slot];
        if (_deferPass2)
        {
            using (new PerfScope(stats, "pass2"))
                ForRowRuns(b.Rows, serialPass2 ? 1 : threads,
                    (r, below, here) => ShadeBufferedRow(b.Y0 + r, b.Sample0, b.Samples, b.Buffers[r], b.Records[r], ref b.Counters[r], below, here,
                        b.Searching ? b.SearchedRows[r] : null));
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

    /// <summary>Chain buffers (deferred Pass-2 only), ray records and counters of one band in flight.</summary>
    private sealed class BandSlot
    {
        public SegmentChainBuffer<TStart>[] Buffers = [];
        public RayRecord[][] Records = [];
        public RowCounters[] Counters = [];
        public int Y0, Rows, Sample0, Samples;
        /// <summary>Rays searched at their source (<see cref="Pass1FromSearched"/>: null where the slot's Pass-2 searches the chain), used while <see cref="Searching"/>.</summary>
        public SearchedHit?[][] SearchedRows = [];
        public bool Searching;

        public void EnsureSearched(int rows, int raysPerRow)
        {
            if (SearchedRows.Length < rows) Array.Resize(ref SearchedRows, rows);
            for (int i = 0; i < rows; i++)
                if (SearchedRows[i] is null || SearchedRows[i].Length < raysPerRow) SearchedRows[i] = new SearchedHit?[raysPerRow];
            Searching = true;
        }

        public void Ensure(int rows, int raysPerRow)
        {
            Searching = false;
            if (Counters.Length < rows) { Array.Resize(ref Buffers, rows); Array.Resize(ref Records, rows); Array.Resize(ref Counters, rows); }
            for (int i = 0; i < rows; i++)
            {
                if (raysPerRow > 0)
                {
                    Buffers[i] ??= new SegmentChainBuffer<TStart>();
                    if (Records[i] is null || Records[i].Length < raysPerRow) Records[i] = new RayRecord[raysPerRow];
                }
                Counters[i] = default;
            }
        }
    }

    /// <summary>
    /// Sample <paramref name="s"/>'s ray of pixel (px, py) and its filter weight; false where the camera has no ray there.
    /// One sample per pixel takes the pixel's centre (the image of a 1-spp render is the centre ray's).
    /// </summary>
    private bool CameraRay(int px, int py, int s, out RayState3 ray, out double weight)
    {
        FilmPoint(px, py, s, out double x, out double y, out double lu, out double lv, out weight);
        return _camera.TryGenerateRay(x, y, lu, lv, out ray);
    }

    /// <summary>Sample <paramref name="s"/>'s film and lens point in pixel (px, py) and its filter weight.</summary>
    private void FilmPoint(int px, int py, int s, out double x, out double y, out double lu, out double lv, out double weight)
    {
        (double u, double v, lu, lv) = SampleSequence.Sample(px, py, s, _snapshot.Render.Seed);
        double dx = 0, dy = 0;
        weight = 1;
        if (_snapshot.Camera.SamplesPerPixel > 1)
        {
            dx = _filter.Sample(u, out double sx);
            dy = _filter.Sample(v, out double sy);
            weight = sx * sy;
        }
        x = px + 0.5 + dx; y = py + 0.5 + dy;
    }

    /// <summary>
    /// The ray bundle's footprint on the first surface a camera sample hit, where its material reads a texture or a
    /// checker (none otherwise, or with footprints off).
    /// </summary>
    private SurfaceFootprint SurfaceFootprintOf(int px, int py, int s, in GeometryHit h) => SurfaceFootprintOf(_snapshot, 0, px, py, s, in h);

    /// <summary>
    /// As above for a hit in universe <paramref name="universe"/> (whose snapshot is <paramref name="scene"/>): the
    /// neighbours cross the hit's tangent plane in that universe only.
    /// </summary>
    private SurfaceFootprint SurfaceFootprintOf(SceneSnapshot scene, int universe, int px, int py, int s, in GeometryHit h)
    {
        if (!_footprints || !SurfaceFootprint.IsUsedAt(scene, in h, out bool textured)) return default;
        int instance = h.InstanceIndex;
        FilmPoint(px, py, s, out double x, out double y, out double lu, out double lv, out _);
        SurfaceFootprint f;
        bool traced = LaneBundle(px, py, s, out BundleReplay<TTransport> replay)
            ? RayBundle.TrySurface(replay, _camera, x, y, lu, lv, h.Position, h.Normal, _footprintScale, out f, universe)
            : RayBundle.TrySurface(_transport, _camera, x, y, lu, lv, h.Position, h.Normal, _footprintScale, out f, universe);
        if (!traced) return default;
        if (!textured) return f;
        var mesh = scene.Meshes[scene.Instances.MeshId[instance]].Mesh;
        return f.WithMeshUv(mesh, scene.Instances.LocalFromWorld[instance], h.PrimitiveId);
    }

    /// <summary>The start of a camera sample's path for its bundle to follow through spawned rays (none with footprints off).</summary>
    private PathTrail Trail(int px, int py, int s)
    {
        if (!_footprints) return default;
        FilmPoint(px, py, s, out double x, out double y, out double lu, out double lv, out _);
        return new PathTrail(x, y, lu, lv, _footprintScale);
    }

    /// <summary>Sky radiance for an escaped camera sample: over its ray bundle's footprint where the sky uses one.</summary>
    private Double3 SkyRadiance(Background sky, int px, int py, int s, in TransportResult r, SkyNeighbour[]? below, SkyNeighbour[]? here)
    {
        if (!_footprints || !sky.UsesFootprint) return sky.Radiance(r.Final.Direction);
        FilmPoint(px, py, s, out double x, out double y, out double lu, out double lv, out _);
        SkyNeighbour left = here is not null && px > 0 ? here[px - 1] : default, under = below is not null ? below[px] : default;
        Double3 end = r.Final.Direction.Normalized();
        SkyFootprint f;
        if (LaneBundle(px, py, s, out BundleReplay<TTransport> replay))
            RayBundle.TrySky(replay, _camera, x, y, lu, lv, end, r.Universe, _footprintScale, out f, in left, in under, py, px);
        else RayBundle.TrySky(_transport, _camera, x, y, lu, lv, end, r.Universe, _footprintScale, out f, in left, in under, py, px);
        return sky.Radiance(r.Final.Direction, in f);
    }

    /// <summary>
    /// The bundle neighbours of camera sample <paramref name="s"/> of pixel (<paramref name="px"/>, <paramref name="py"/>)
    /// as traced in lanes by <see cref="GrinLaneRow"/>, while that row is being shaded on this thread; false otherwise.
    /// </summary>
    private bool LaneBundle(int px, int py, int s, out BundleReplay<TTransport> replay)
    {
        replay = default;
        if (!_hasGrinLanes || GrinLaneRowScratch.OfThread is not { } row || row.ShadingRow != py || !ReferenceEquals(row.ShadingOwner, this)) return false;
        int k = s - row.Sample0;
        if (k < 0 || k >= row.Samples) return false;
        replay = new BundleReplay<TTransport>(_transport, row, px * row.Samples + k);
        return true;
    }

    /// <summary>Whether pixel <paramref name="pixel"/> has met the adaptive noise target with the samples it holds.</summary>
    private bool Converged(int pixel) =>
        _adaptive.Enabled && _adaptive.Converged(_film.SampleCount[pixel], _film.LuminanceSum[pixel], _film.LuminanceSquares[pixel]);

    /// <summary>A sample whose film point has no ray: black, counted as a sample but not as a ray.</summary>
    private void FinishNoRay(int px, int py, int s)
    {
        int pixel = py * _film.Width + px;
        _film.AddSample(pixel, default);
        if (s == 0) _film.Termination[pixel] = (byte)TerminationCode.NoRay;
    }

    /// <summary>Pass-1 and Pass-2 of a row together: each segment is tested as the transport produces it.</summary>
    private void StreamRow(int py, int sample0, int samples, ref RowCounters counters, SkyNeighbour[]? below, SkyNeighbour[]? here)
    {
        RefineTally tally = BeginRow(py, sample0);
        int width = _film.Width;
        // Straight flights share one search per row: no transport loop or sink, no copy of the transport and geometry per ray.
        var straight = _fliesStraight ? new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, tally) : default;
        for (int px = 0; px < width; px++)
        {
            int pixel = py * width + px;
            tally.PixelLeft = _refine.PixelBudget - _film.RefinedSegments[pixel];
            long refinedBefore = tally.Refined;
            for (int k = 0; k < samples && !Converged(pixel); k++)
            {
                int s = sample0 + k;
                if (!CameraRay(px, py, s, out RayState3 ray, out double weight)) { FinishNoRay(px, py, s); continue; }
                List<RaySeg>? recorded = s == 0 && Overlay is { } o && o.Watches(px, py) ? new List<RaySeg>() : null;
                if (_fliesStraight && recorded is null)
                {
                    straight.Restart(in tally);
                    TransportResult flown = StraightRayHits.Trace(in _flight, in ray, _maxSegmentsPerRay, ref straight);
                    Finish(px, py, s, weight, in flown, ref straight, default, ref counters, below, here);
                    tally = straight.Tally;
                    continue;
                }
                var sink = new RefinedFirstHitSink<TTransport, TStart, TGeometry, CappedRecorder>(
                    new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, tally), new CappedRecorder(_maxSegmentsPerRay, recorded));
                TransportResult result = _transport.Advance(ray, ref sink, ref sink);
                Finish(px, py, s, weight, in result, ref sink.Search, recorded is null ? default : CollectionsMarshal.AsSpan(recorded), ref counters, below, here);
                tally = sink.Search.Tally;
            }
            _film.RefinedSegments[pixel] += (int)(tally.Refined - refinedBefore);
        }
        EndRow(py, in tally);
    }

    /// <summary>
    /// Whether rows go through the lane-parallel geodesic transport (<see cref="GeodesicLanes"/>: Kerr–Schild with DOPRI5 on
    /// a CPU with 256- or 512-bit vectors): only where a whole ray is needed anyway, with nothing to hit (no surfaces, so no
    /// ray would stop early), no adaptive sampling and no overlay recording. The image is the streaming path's, byte for byte.
    /// </summary>
    private bool LanesApply => _laneSwitch && GeodesicLanes.Runs<TTransport>() && !_adaptive.Enabled && Overlay is null && Composite is null
        && _snapshot.Atlas is null && _snapshot.Instances.Count == 0;

    /// <summary>
    /// A row through the lane-parallel transport: its chains traced several rays at a time into the row's buffer, then
    /// shaded in pixel and sample order as a deferred row is, which gives what <see cref="StreamRow"/> gives.
    /// </summary>
    private void LaneRow(int py, int sample0, int samples, ref RowCounters counters, SkyNeighbour[]? below, SkyNeighbour[]? here)
    {
        // The row is shaded as soon as it is traced, so its chains live in the worker's scratch, not in the band's slot.
        var scratch = LaneRowScratch.ForThread();
        scratch.Ensure(_film.Width * samples);
        SegmentChainBuffer<GeodesicSegmentStart> row = scratch.Row;
        RayRecord[] records = scratch.Records;
        row.Clear();
        int count = 0;
        for (int px = 0; px < _film.Width; px++)
        for (int k = 0; k < samples; k++)
        {
            int slot = px * samples + k;
            if (!CameraRay(px, py, sample0 + k, out RayState3 ray, out double weight))
            {
                records[slot] = new RayRecord { Start = row.Count, Count = 0, Result = new TransportResult { Termination = TerminationCode.NoRay } };
                continue;
            }
            scratch.Rays[count] = ray; scratch.Slot[count] = slot; scratch.Weight[count] = weight;
            count++;
        }
        // Pass-2 reads a chain only to test it against geometry or record it for the overlay; LanesApply rules out both.
        var feed = new LaneRowFeed(scratch, count, row, records, _maxSegmentsPerRay, keepChains: _refine.AnyGeometry || Overlay is not null);
        GeodesicLanes.Advance(in _transport, ref feed);
        counters.LaneRays += count;
        ShadeBufferedRow(py, sample0, samples, (SegmentChainBuffer<TStart>)(object)row, records, ref counters, below, here);
    }

    /// <summary>
    /// Whether rows go through the lane-parallel GRIN transport (<see cref="GrinLaneTransport"/>: analytic fields it takes,
    /// DOPRI5, a CPU with 256- or 512-bit vectors), with no adaptive sampling and no overlay recording. Rays are traced
    /// whole, past their first hit: a GRIN ray that has left the fields flies straight to the next field or out of the scene
    /// in one segment, so the waste is a segment or two per ray (more only where a surface stands in front of a field).
    /// The image is the streaming path's, byte for byte.
    /// </summary>
    private bool GrinLanesApply => _laneSwitch && _hasGrinLanes && GrinLaneTransport.HardwareAccelerated && !_adaptive.Enabled && Overlay is null
        && Composite is null && _snapshot.Atlas is null && !_fliesStraight; // a ray that is one straight segment needs no lanes (StreamRow's straight flight)

    /// <summary>
    /// A row through the lane-parallel GRIN transport, then shaded as a deferred row is (as <see cref="LaneRow"/>). With
    /// footprints on, each camera sample's two bundle neighbours (film x and y + <see cref="RayBundle.Offset"/>, the ones
    /// <see cref="RayBundle"/> traces first) go through the lanes with it, interleaved, and the shading replays their
    /// chains (<see cref="LaneBundle"/>) instead of tracing them one at a time.
    /// </summary>
    private void GrinLaneRow(int py, int sample0, int samples, ref RowCounters counters, SkyNeighbour[]? below, SkyNeighbour[]? here)
    {
        var scratch = GrinLaneRowScratch.ForThread();
        scratch.Ensure(_film.Width * samples);
        scratch.Row.Clear(); scratch.Bundle.Clear();
        int count = 0, cameraRays = 0;
        for (int px = 0; px < _film.Width; px++)
        for (int k = 0; k < samples; k++)
        {
            int slot = px * samples + k;
            var none = new RayRecord { Result = new TransportResult { Termination = TerminationCode.NoRay } };
            scratch.Records[slot] = none;
            scratch.BundleRecords[2 * slot] = scratch.BundleRecords[2 * slot + 1] = none;
            if (!CameraRay(px, py, sample0 + k, out RayState3 ray, out double weight)) continue;
            Add(scratch, ref count, ray, slot, weight, bundle: false);
            cameraRays++;
            if (!_footprints) continue;
            FilmPoint(px, py, sample0 + k, out double x, out double y, out double lu, out double lv, out _);
            // RayBundle's first neighbours: side +1 along film x, then along film y (x + h·ax, y + h·ay with h = Offset).
            for (int axis = 0; axis < 2; axis++)
            {
                int ax = axis == 0 ? 1 : 0, ay = 1 - ax;
                double h = 1 * RayBundle.Offset;
                if (!_camera.TryGenerateRay(x + h * ax, y + h * ay, lu, lv, out RayState3 neighbour)) continue;
                scratch.BundleStarts[2 * slot + axis] = neighbour;
                Add(scratch, ref count, neighbour, 2 * slot + axis, 0, bundle: true);
            }
        }
        var feed = new GrinLaneRowFeed(scratch, count, _maxSegmentsPerRay);
        _grinLanes.Advance(ref feed);
        counters.LaneRays += cameraRays;
        scratch.ShadingRow = py; scratch.Sample0 = sample0; scratch.Samples = samples; scratch.ShadingOwner = this;
        try { ShadeBufferedRow(py, sample0, samples, (SegmentChainBuffer<TStart>)(object)scratch.Row, scratch.Records, ref counters, below, here); }
        finally { scratch.ShadingRow = -1; scratch.ShadingOwner = null; }

        static void Add(GrinLaneRowScratch s, ref int count, in RayState3 ray, int slot, double weight, bool bundle)
        {
            s.Rays[count] = ray; s.Slot[count] = slot; s.Weight[count] = weight; s.IsBundle[count] = bundle;
            count++;
        }
    }

    /// <summary>Pass-1 of a deferred row: chains, their start states and step counts into the row's buffer.</summary>
    private void BufferRow(int py, int sample0, int samples, SegmentChainBuffer<TStart> buffer, RayRecord[] records)
    {
        buffer.Clear();
        int width = _film.Width;
        for (int px = 0; px < width; px++)
        for (int k = 0; k < samples; k++)
        {
            int start = buffer.Count;
            if (!CameraRay(px, py, sample0 + k, out RayState3 ray, out double weight))
            {
                records[px * samples + k] = new RayRecord { Start = start, Count = 0, Result = new TransportResult { Termination = TerminationCode.NoRay } };
                continue;
            }
            var sink = new ChainSink<TStart>(buffer, _maxSegmentsPerRay);
            TransportResult result = _transport.Advance(ray, ref sink, ref sink);
            records[px * samples + k] = new RayRecord { Start = start, Count = buffer.Count - start, Result = result, Weight = weight };
        }
    }

    /// <summary>
    /// Pass-1 of a band from chains traced elsewhere (a GPU kernel), into buffer slot <paramref name="slot"/>, for the deferred
    /// <see cref="Pass2"/> to test and shade as it does its own (deferred renderers only). Rows are filled in order, pixels
    /// and their samples in the order <see cref="Pass1"/> traces them.
    /// </summary>
    /// <exception cref="System.InvalidOperationException">The renderer streams Pass-2 inside Pass-1 (made without <c>deferPass2</c>).</exception>
    public void Pass1From<TSource>(int slot, int y0, int rows, int sample0, int samples, ref TSource source) where TSource : IChainSource<TStart>
    {
        if (!_deferPass2) throw new InvalidOperationException("chains traced elsewhere need a deferred renderer (deferPass2: true), whose Pass-2 runs after Pass-1");
        rows = Math.Min(rows, _film.Height - y0);
        BandSlot b = Slot(slot, rows, _film.Width * samples);
        b.Y0 = y0; b.Rows = rows; b.Sample0 = sample0; b.Samples = samples;
        for (int r = 0; r < rows; r++)
        {
            SegmentChainBuffer<TStart> buffer = b.Buffers[r];
            buffer.Clear();
            for (int px = 0; px < _film.Width; px++)
            for (int k = 0; k < samples; k++)
            {
                int start = buffer.Count;
                bool traced = source.Append(px, y0 + r, sample0 + k, buffer, out TransportResult result, out double weight);
                b.Records[r][px * samples + k] = traced
                    ? new RayRecord { Start = start, Count = buffer.Count - start, Result = result, Weight = weight }
                    : new RayRecord { Start = start, Count = 0, Result = new TransportResult { Termination = TerminationCode.NoRay } };
            }
        }
    }

    /// <summary>Pass-2 of a deferred row over its buffered chains, in the same order and with the same search as <see cref="StreamRow"/>.</summary>
    private void ShadeBufferedRow(int py, int sample0, int samples, SegmentChainBuffer<TStart> buffer, RayRecord[] records, ref RowCounters counters,
        SkyNeighbour[]? below, SkyNeighbour[]? here, SearchedHit?[]? searched = null)
    {
        RefineTally tally = BeginRow(py, sample0);
        int width = _film.Width;
        for (int px = 0; px < width; px++)
        {
            int pixel = py * width + px;
            tally.PixelLeft = _refine.PixelBudget - _film.RefinedSegments[pixel];
            long refinedBefore = tally.Refined;
            for (int k = 0; k < samples; k++)
            {
                ref RayRecord rec = ref records[px * samples + k];
                if (rec.Result.Termination == TerminationCode.NoRay) { FinishNoRay(px, py, sample0 + k); continue; }
                if (searched?[px * samples + k] is { } found) { FinishSearched(px, py, sample0 + k, in rec, in found, ref tally, ref counters); continue; }
                ReadOnlySpan<RaySeg> chain = buffer.Slice(rec.Start, rec.Count);
                ReadOnlySpan<TStart> starts = buffer.Starts(rec.Start, rec.Count);
                ReadOnlySpan<int> steps = buffer.Steps(rec.Start, rec.Count);
                var search = new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, tally);
                for (int j = 0; j < chain.Length && search.Offer(in chain[j], in starts[j], steps[j]); j++) { }
                // What the streamed ray would have reported: it stops at the hit segment, with the interface loss before it.
                TransportResult result = rec.Result;
                if (search.Hit)
                {
                    result.Steps = search.HitSteps; result.Segments = search.HitSegment + 1;
                    if (typeof(TStart) == typeof(RayState3))
                        result.InterfaceLoss = Unsafe.As<TStart, RayState3>(ref Unsafe.AsRef(in starts[search.HitSegment])).InterfaceLoss;
                }
                Finish(px, py, sample0 + k, rec.Weight, in result, ref search, search.Hit ? chain[..(search.HitSegment + 1)] : chain, ref counters, below, here);
                tally = search.Tally;
            }
            _film.RefinedSegments[pixel] += (int)(tally.Refined - refinedBefore);
        }
        EndRow(py, in tally);
    }

    private RefineTally BeginRow(int py, int sample0)
    {
        if (sample0 == 0)
        {
            _film.Refinement.ResetRow(py);
            Array.Clear(_film.RefinedSegments, py * _film.Width, _film.Width);
        }
        return new RefineTally { RowLeft = _rowBudget - _film.Refinement.RefinedInRow(py) };
    }

    private void EndRow(int py, in RefineTally t)
    {
        _film.Refinement.AddRow(py, t.Refined, t.Fallbacks, t.Unresolved, t.SubChords, t.Steps);
        _film.ResolveRow(py);
    }

    /// <summary>Shades one sample, adds it to the film, writes AOVs for sample 0 and counts it.</summary>
    /// <remarks>
    /// <paramref name="below"/> and <paramref name="here"/> hold the escaped camera rays of the row below and of this row
    /// (null without sky neighbours); the sample's own is recorded in <paramref name="here"/> once it is shaded.
    /// </remarks>
    private void Finish(int px, int py, int s, double weight, in TransportResult result, ref RayHitSearch<TTransport, TStart, TGeometry> search,
        ReadOnlySpan<RaySeg> chain, ref RowCounters c, SkyNeighbour[]? below, SkyNeighbour[]? here)
    {
        int pixel = py * _film.Width + px;
        Double3 normal = default;
        // The followed branch carries the Fresnel transmittances of the index jumps it crossed. Atlas scenes (diffuse
        // surfaces only: specular materials need the GRIN transport) shade a hit with the materials of its own universe.
        Double3 radiance = result.Throughput * (search.Hit
            ? _snapshot.Atlas is null
                ? _paths.Shade(in search.HitInfo, _paths.Arriving(ref search), 1, result.Throughput, ref search.Tally, ref c, out normal,
                    SurfaceFootprintOf(px, py, s, in search.HitInfo), Trail(px, py, s))
                : ShadeAtlasHit(ref search.HitInfo, search.HitDirection, search.HitUniverse, out normal, px, py, s)
            : ShadeEnd(px, py, s, in result, ref c, below, here));
        // What a sky bundle's neighbour from this pixel would report: its end where it escaped (with no geometry met, as a
        // neighbour traced without geometry would), nothing otherwise (that bundle then traces it).
        if (here is not null)
            here[px] = !search.Hit && result.Termination == TerminationCode.Escaped ? SkyNeighbour.Escaped(py, px, result.Final.Direction, result.Universe) : default;
        if (search.Hit) c.Hits++;
        _film.AddSample(pixel, radiance, weight);
        c.Rays++;
        c.Steps += result.Steps;
        c.Segments += result.Segments;
        c.RejectedSteps += result.RejectedSteps;
        c.Candidates += search.Candidates;
        c.MaxConstraintDrift = Math.Max(c.MaxConstraintDrift, result.MaxConstraintDrift);
        c.MaxSegmentsPerRay = Math.Max(c.MaxSegmentsPerRay, result.Segments);
        if (s != 0) return;
        WriteAovs(pixel, in result, ref search, normal);
        if (Overlay is { } overlay)
        {
            GeometryHit h = search.HitInfo;
            if (search.Hit) overlay.Offer(px, py, chain, true, h.Position, normal);
            else if (result.HitDisk) overlay.Offer(px, py, chain, true, result.Final.Position, DiskNormal(in result));
            else overlay.Offer(px, py, chain, false, default, default);
        }
    }

    /// <summary>Radiance of a ray that hit no geometry: the disk, the sky of its universe (both shifted by g), or black.</summary>
    private Double3 ShadeEnd(int px, int py, int s, in TransportResult r, ref RowCounters c, SkyNeighbour[]? below, SkyNeighbour[]? here)
    {
        if (r.HitDisk) { c.Hits++; return _shading.DiskRadiance(in r); }
        switch (r.Termination)
        {
            case TerminationCode.Escaped:
                c.Escaped++;
                return _shading.Sky(SkyRadiance(_skies is not null ? _skies[r.Universe] : r.Universe == 0 ? _sky : _farSky, px, py, s, in r, below, here), r.FrequencyRatio);
            case TerminationCode.Composited:
                return Composite?.Radiance(r.Universe, r.Final.Position, r.Final.Direction) ?? default;
            case TerminationCode.MaxSteps: c.MaxSteps++; return default;
            case TerminationCode.NumericalFailure: c.Failures++; return default;
            default: return default; // a horizon, or a ray its sink stopped (segment cap): no light
        }
    }

    /// <summary>
    /// Shades a hit with the materials, meshes and light of the universe it lies in, its checker or texture filtered over
    /// the ray bundle's footprint there (the neighbours follow the same atlas transport and cross the hit's tangent plane
    /// in the same universe).
    /// </summary>
    private Double3 ShadeAtlasHit(ref GeometryHit h, Double3 direction, int universe, out Double3 facingNormal, int px, int py, int s)
    {
        SceneSnapshot scene = _snapshot.Atlas is { } atlas ? atlas.Universe(_snapshot, universe) : _snapshot;
        facingNormal = Double3.Dot(h.Normal, direction) > 0 ? -h.Normal : h.Normal;
        int instance = h.InstanceIndex;
        int material = scene.Instances.MaterialIndex[instance];
        SurfaceFootprint footprint = SurfaceFootprintOf(scene, universe, px, py, s, in h);
        if (h.PrimitiveId < 0)
            return SurfaceShading.Shade(scene.Materials, material, scene.Light, h.Position, facingNormal, false, default, 1, in footprint);
        var mesh = scene.Meshes[scene.Instances.MeshId[instance]].Mesh;
        var surface = MeshSurface.At(mesh, scene.Instances.LocalFromWorld[instance], h.PrimitiveId, h.U, h.V, facingNormal);
        facingNormal = surface.Normal;
        return SurfaceShading.Shade(scene.Materials, material, scene.Light, h.Position, surface.Normal, surface.HasUv, surface.Uv, 1, in footprint);
    }

    /// <summary>The disk plane's normal (the metric's placed spin axis) facing the arriving ray.</summary>
    private Double3 DiskNormal(in TransportResult r) => Double3.Dot(_diskAxis, r.Final.Direction) > 0 ? -_diskAxis : _diskAxis;

    private void WriteAovs(int pixel, in TransportResult result, ref RayHitSearch<TTransport, TStart, TGeometry> search, Double3 normal)
    {
        bool hit = search.Hit || result.HitDisk;
        _film.Termination[pixel] = (byte)(hit ? TerminationCode.Hit : result.Termination);
        _film.StepCount[pixel] = result.Steps;
        _film.Universe[pixel] = (byte)(search.Hit ? search.HitUniverse : result.Universe);
        _film.FrequencyRatio[pixel] = search.Hit ? float.NaN
            : result.HitDisk || result.Termination == TerminationCode.Escaped ? (result.FrequencyRatio == 0 ? 1f : (float)result.FrequencyRatio)
            : float.NaN;
        if (!hit) return;
        if (result.HitDisk && !search.Hit)
        {
            _film.HitDistance[pixel] = (float)result.Final.PathLength;
            normal = DiskNormal(in result);
        }
        else
        {
            GeometryHit h = search.HitInfo;
            _film.HitDistance[pixel] = (float)search.PathToHit;
            _film.InstanceId[pixel] = h.InstanceIndex;
            _film.PrimitiveId[pixel] = h.PrimitiveId;
            if (h.PrimitiveId >= 0) { _film.Barycentrics[pixel * 2] = (float)h.U; _film.Barycentrics[pixel * 2 + 1] = (float)h.V; }
        }
        _film.Normal[pixel * 3] = (float)normal.X; _film.Normal[pixel * 3 + 1] = (float)normal.Y; _film.Normal[pixel * 3 + 2] = (float)normal.Z;
    }

    /// <summary>The streamed chain's end of the line: a per-ray segment cap, and the chain of a watched pixel for the overlay.</summary>
    private struct CappedRecorder(int cap, List<RaySeg>? recorded) : ISegmentSink
    {
        private int _count;

        public bool Accept(in RaySeg segment)
        {
            recorded?.Add(segment);
            return ++_count < cap;
        }
    }
}
