using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Threading;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// What one part render did. <c>Skipped</c>: the part was already complete on disk (same scene, configuration and machine
/// fingerprint) and nothing was rendered; <c>Interrupted</c>: Ctrl-C came first and nothing was written.
/// </summary>
public sealed record PartOutcome(PartPaths Paths, PartManifest Manifest, bool Skipped, bool Interrupted, RenderStats Stats, double WallSeconds);

/// <summary>
/// Renders one part of a split render (<see cref="TaskSlot"/>) and writes its part file and manifest. The pixels are the
/// band renderer's, called for the part's rows (tiles) or sample indices (samples) exactly as a whole render calls it:
/// each row is written by one worker and samples are added in sample order, so a pixel does not depend on which
/// machine rendered which part (BandRenderer's contract).
/// </summary>
public static class PartRenderer
{
    /// <exception cref="UsageException">A setting that a part cannot honour, or a scene that cannot be rendered.</exception>
    /// <exception cref="OutputException">The part file or manifest cannot be written.</exception>
    public static PartOutcome Run(RenderRequest request, TaskSlot slot, IProgress<RenderProgress>? progress = null, CancellationToken cancellation = default)
    {
        Refuse(request, slot);
        var paths = PartPaths.For(request.OutputPng, slot.Index, slot.Count);
        OutputPathCheck.EnsureWritable(paths.Data);
        OutputPathCheck.EnsureWritable(paths.Manifest);
        var clock = Stopwatch.StartNew();
        var stats = new RenderStats();
        EffectiveConfig config;
        using (new PerfScope(stats, "load")) config = HeadlessRenderer.ResolveConfig(request);
        request.Log?.Invoke(config.Banner);
        if (config.TimeBudgetSeconds is not null)
            throw new UsageException("a time budget (budget.timeBudgetSeconds) makes the image depend on the machine's speed; a split render needs every part complete, so drop the budget.");
        SceneDescription scene = config.Scene;
        int spp = Math.Max(1, scene.Camera.SamplesPerPixel);
        PartRange range = slot.Mode switch
        {
            SplitMode.Tiles when slot.Count > scene.Camera.Height =>
                throw new UsageException($"--split tiles cuts the film's {scene.Camera.Height} rows into parts, so at most {scene.Camera.Height} tasks (got {slot.Count})."),
            SplitMode.Tiles => PartRange.Of(slot.Index, slot.Count, scene.Camera.Height),
            _ when slot.Count > spp =>
                throw new UsageException($"--split samples gives each part whole samples, so at most {spp} tasks at {spp} spp (got {slot.Count}); raise --spp or use --split tiles."),
            _ => PartRange.Of(slot.Index, slot.Count, spp),
        };
        PartManifest expected = Describe(request, config, slot, range, paths, fallbacks: 0, bytes: 0, sha: "");
        if (Complete(paths, expected) is { } done)
        {
            request.Log?.Invoke($"part {slot.Index} of {slot.Count} is already complete ({paths.Manifest}); skipped.");
            return new PartOutcome(paths, done, Skipped: true, Interrupted: false, stats, clock.Elapsed.TotalSeconds);
        }
        RenderMemoryEstimate.Of(config, request).ThrowIfTooLarge(request.MemoryLimitBytes);

        long fallbacks = 0, bytes = 0;
        string sha = "";
        bool interrupted = false;
        SceneFile.EntityLocator.Located(request.ScenePath, () =>
        {
            try
            {
                if (scene.Metric is { } metric) TransportSelector.CheckCamera(metric, scene.Camera);
                SceneSnapshot snapshot = SnapshotBuilder.Build(scene, stats);
                AtomicFileWriter.Write(paths.Data, stream =>
                {
                    using var writer = new PartFile.Writer(stream);
                    var job = new Job(snapshot, config, request, range, stats, progress, cancellation);
                    fallbacks = slot.Mode == SplitMode.Tiles ? job.Tiles(writer) : job.Samples(writer);
                    // Ctrl-C: the temporary is dropped and no manifest is written, so the part stays to do.
                    if (cancellation.IsCancellationRequested) throw new OperationCanceledException();
                    bytes = writer.Bytes; sha = writer.Sha256();
                });
            }
            catch (RendererCore.Relativity.Metrics.MetricSetupException e) { throw new UsageException(e.Message); }
            catch (OperationCanceledException) { interrupted = true; }
            return 0;
        });
        PartManifest manifest = expected with { BudgetFallbacks = fallbacks, PartBytes = bytes, PartSha256 = sha };
        if (!interrupted) manifest.Write(paths.Manifest);
        return new PartOutcome(paths, manifest, Skipped: false, interrupted, stats, clock.Elapsed.TotalSeconds);
    }

    private static void Refuse(RenderRequest r, TaskSlot slot)
    {
        if (slot.Mode == SplitMode.Frames)
            throw new UsageException("--split frames is not a split of one image: give each task its own frames with --frames A..B (e.g. from SLURM_ARRAY_TASK_ID in the job script), or split each frame with --split tiles or --split samples.");
        if (r.OutputPng == RenderRequest.StandardOutput) throw new UsageException("a split render writes part files beside -o's path, so -o must name the final PNG file, not -.");
        string? merged = r.OutputLinear is not null ? "--linear" : r.Aovs.Count > 0 || r.EmbeddedAovs.Count > 0 ? "--aov" : null;
        if (merged is not null) throw new UsageException($"{merged} is an output of the whole image: a part writes only its part file, so give {merged} to `xprimeray merge`.");
        if (r.StatsJson is not null) throw new UsageException("--stats reports one render's counters and timings, and a part is not one: drop it (each part prints its rays and time unless -q).");
        if (r.DebugPixels.Count > 0 || r.OverlayPng is not null || r.Polylines is not null)
            throw new UsageException("--debug-pixel, --overlay and --polylines record single rays of one render; render them without --task-index.");
        if (r.TimeBudgetSeconds is not null)
            throw new UsageException("--time-budget makes the image depend on the machine's speed; a split render needs every part complete, so drop it.");
        if (r.Frame is not null) throw new UsageException("a part renders one image; --frames and --split cannot be combined: render each frame's parts with the frame's own scene settings, or give frames to tasks with --frames A..B.");
        if (r.Threads < 1) throw new UsageException($"--threads must be at least 1 (got {r.Threads}).");
    }

    /// <summary>The manifest on disk when it describes this very part and its part file is intact.</summary>
    private static PartManifest? Complete(PartPaths paths, PartManifest expected)
    {
        if (!File.Exists(paths.Manifest) || !File.Exists(paths.Data)) return null;
        PartManifest found;
        try { found = PartManifest.Read(paths.Manifest); }
        catch (UsageException) { return null; }
        if (found.FirstDifference(expected) is not null || found.TaskIndex != expected.TaskIndex || found.RangeStart != expected.RangeStart
            || found.RangeEnd != expected.RangeEnd || found.PartFile != expected.PartFile || new FileInfo(paths.Data).Length != found.PartBytes) return null;
        using var stream = File.OpenRead(paths.Data);
        string sha = Convert.ToHexString(System.Security.Cryptography.SHA256.HashData(stream)).ToLowerInvariant();
        return sha == found.PartSha256 ? found : null;
    }

    private static PartManifest Describe(RenderRequest request, EffectiveConfig config, TaskSlot slot, PartRange range, PartPaths paths,
        long fallbacks, long bytes, string sha)
    {
        SceneDescription scene = config.Scene;
        return new PartManifest
        {
            Software = $"{HeadlessRenderer.Software} {HeadlessRenderer.Version}",
            Scene = Path.GetFileName(request.ScenePath), ScenePath = Path.GetFullPath(request.ScenePath),
            SceneSha256 = config.Values["scene.sha256"], ConfigHash = config.Hash,
            Split = slot.Mode.ToString().ToLowerInvariant(), TaskIndex = slot.Index, TaskCount = slot.Count,
            RangeStart = range.Start, RangeEnd = range.End,
            Width = scene.Camera.Width, Height = scene.Camera.Height, SamplesPerPixel = Math.Max(1, scene.Camera.SamplesPerPixel),
            Exposure = scene.Render.Exposure,
            RefinePixelBudget = scene.Render.RefinePixelBudget, RefineRowBudget = (long)scene.Render.RefineFrameBudgetPerPixel * scene.Camera.Width,
            BudgetFallbacks = fallbacks,
            PngText = Provenance.Entries(config, request, scene.Camera.Height).Select(kv => new[] { kv.Key, kv.Value }).ToList(),
            ConfigValues = new Dictionary<string, string>(config.Values),
            Runtime = RuntimeFingerprint.Current,
            PartFile = Path.GetFileName(paths.Data), PartBytes = bytes, PartSha256 = sha,
        };
    }

    /// <summary>The band loops of one part.</summary>
    private sealed class Job(SceneSnapshot snapshot, EffectiveConfig config, RenderRequest request, PartRange range, RenderStats stats,
        IProgress<RenderProgress>? progress, CancellationToken cancellation)
    {
        private readonly bool _legacy = request.Backend == BackendMode.Legacy;
        private readonly int _rowsPerBand = Math.Max(1, config.RowsPerBand);
        private readonly int _width = snapshot.Camera.Width, _height = snapshot.Camera.Height;

        /// <summary>Rows [start, end) with every sample; the part file holds those rows of every film array.</summary>
        public long Tiles(PartFile.Writer writer)
        {
            var film = new FilmBuffer(_width, _height);
            int spp = Math.Max(1, snapshot.Camera.SamplesPerPixel);
            Bands(film, 0, spp, range.Start, range.End, done => done);
            if (cancellation.IsCancellationRequested) return 0;
            foreach (var c in new[] { FilmChannels.RadianceChannel }.Concat(FilmChannels.FirstSample).Concat(FilmChannels.AllSamples))
            {
                int perRow = _width * c.Components * c.ElementBytes;
                writer.Section(c.Name, c.ElementBytes, c.Bytes(film).Slice(range.Start * perRow, range.Length * perRow));
            }
            return film.Refinement.BudgetFallbacks;
        }

        /// <summary>
        /// Samples [start, end) over the whole film, one sample per film: a film that received one sample holds its exact
        /// radiance in <see cref="FilmBuffer.RadianceSums"/>, written as one section per sample. The part holding sample 0
        /// also writes the AOVs (they describe sample 0); every part writes its refinement counts and sample counts.
        /// </summary>
        public long Samples(PartFile.Writer writer)
        {
            int[] refinements = new int[_width * _height];
            int[] counts = new int[_width * _height];
            long fallbacks = 0;
            int samples = range.Length;
            for (int s = range.Start; s < range.End && !cancellation.IsCancellationRequested; s++)
            {
                var film = new FilmBuffer(_width, _height);
                int before = (s - range.Start) * _height;
                Bands(film, s, 1, 0, _height, done => (before + done) / samples);
                if (cancellation.IsCancellationRequested) break;
                if (s == 0)
                    foreach (var c in FilmChannels.FirstSample) writer.Section(c.Name, c.ElementBytes, c.Bytes(film));
                writer.Section(FilmChannels.Sample, sizeof(double), System.Runtime.InteropServices.MemoryMarshal.AsBytes(film.RadianceSums));
                for (int p = 0; p < refinements.Length; p++) { refinements[p] += film.RefinedSegments[p]; counts[p] += film.SampleCount[p]; }
                fallbacks += film.Refinement.BudgetFallbacks;
            }
            writer.Section(FilmChannels.Refinements, sizeof(int), System.Runtime.InteropServices.MemoryMarshal.AsBytes(refinements.AsSpan()));
            writer.Section(FilmChannels.SampleCount, sizeof(int), System.Runtime.InteropServices.MemoryMarshal.AsBytes(counts.AsSpan()));
            return fallbacks;
        }

        private void Bands(FilmBuffer film, int sample0, int samples, int y0, int y1, Func<int, int> shownRows)
        {
            IBandRenderer bands = BandRenderers.Create(snapshot, film, config.MaxSegmentsPerRay, null, deferPass2: _legacy, threads: request.Threads);
            for (int y = y0; y < y1 && !cancellation.IsCancellationRequested; y += _rowsPerBand)
            {
                bands.RenderBand(y, Math.Min(_rowsPerBand, y1 - y), sample0, samples, request.Threads, _legacy, stats);
                progress?.Report(new RenderProgress(shownRows(Math.Min(y1, y + _rowsPerBand) - y0), y1 - y0));
            }
        }
    }
}
