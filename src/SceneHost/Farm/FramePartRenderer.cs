using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Security.Cryptography;
using System.Threading;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.SceneHost.Animation;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// What one frames part did: the frames it holds, and whether it rendered them, found them complete on disk
/// (<c>Skipped</c>) or was interrupted before its manifest was written.
/// </summary>
public sealed record FramePartOutcome(PartPaths Paths, PartManifest Manifest, FrameRange Frames, bool Skipped, bool Interrupted, double WallSeconds);

/// <summary>
/// Part I of N of a <c>--split frames</c> render: a contiguous block of the sequence's frames, part I holding frames
/// first + ⌊I·F/N⌋ … first + ⌊(I+1)·F/N⌋ − 1 of the F frames (<see cref="PartRange.Of"/>), each rendered exactly as
/// <c>render --frames</c> renders it and written to its final numbered files; then a manifest that lists every frame's files
/// with their SHA-256, so <see cref="PartMerger"/> can check the whole sequence and a re-run can skip a complete part.
/// </summary>
public static class FramePartRenderer
{
    /// <summary>The frames part <paramref name="index"/> of <paramref name="count"/> renders of <paramref name="sequence"/>.</summary>
    public static FrameRange FramesOf(int index, int count, FrameRange sequence)
    {
        var r = PartRange.Of(index, count, sequence.Count);
        return new FrameRange(sequence.First + r.Start, sequence.First + r.End - 1);
    }

    /// <param name="template">The render's request (unnumbered outputs, no frame).</param>
    /// <param name="sequence">The frames of the whole split render (<c>--frames A..B</c>).</param>
    /// <param name="framesPerSecond">The shot's frame rate, recorded for the merge's movie.</param>
    /// <param name="slot">Which part this is.</param>
    /// <param name="requestOf">The request of one frame, its outputs numbered (what <c>render --frames</c> renders).</param>
    /// <param name="renderFrame">Renders one frame's request (the caller shows its progress) and returns what it wrote.</param>
    /// <param name="cancellation">Ctrl-C: no manifest is written (the frame in progress may be left partial), so a re-run renders the part again.</param>
    /// <exception cref="UsageException">More tasks than frames, or a setting a part cannot honour.</exception>
    public static FramePartOutcome Run(RenderRequest template, FrameRange sequence, double framesPerSecond, TaskSlot slot,
        Func<int, RenderRequest> requestOf, Func<RenderRequest, RenderOutcome> renderFrame, CancellationToken cancellation = default)
    {
        Refuse(template, sequence, slot);
        var clock = Stopwatch.StartNew();
        var paths = PartPaths.For(template.OutputPng, slot.Index, slot.Count);
        OutputPathCheck.EnsureWritable(paths.Manifest);
        FrameRange mine = FramesOf(slot.Index, slot.Count, sequence);
        string folder = Path.GetDirectoryName(Path.GetFullPath(paths.Manifest))!;
        // The effective configuration is the shot's, the same at every frame (docs/SCENE_FORMAT.md, animation).
        EffectiveConfig config = HeadlessRenderer.ResolveConfig(template with { Frame = sequence.First });
        template.Log?.Invoke(config.Banner);
        if (config.TimeBudgetSeconds is not null)
            throw new UsageException("a time budget (budget.timeBudgetSeconds) makes the image depend on the machine's speed; a split render needs every frame complete, so drop the budget.");
        PartManifest expected = Describe(template, config, slot, sequence, framesPerSecond, mine,
            [.. Enumerable.Range(mine.First, mine.Count).Select(f => new FrameOutputs(f, Expected(requestOf(f), folder)))]);
        if (Complete(paths, expected, folder) is { } done)
        {
            template.Log?.Invoke($"part {slot.Index} of {slot.Count} (frames {mine}) is already complete ({paths.Manifest}); skipped.");
            return new FramePartOutcome(paths, done, mine, Skipped: true, Interrupted: false, clock.Elapsed.TotalSeconds);
        }
        var frames = new List<FrameOutputs>();
        for (int f = mine.First; f <= mine.Last; f++)
        {
            RenderRequest request = requestOf(f);
            RenderOutcome outcome = renderFrame(request);
            if (cancellation.IsCancellationRequested || !outcome.Complete)
                return new FramePartOutcome(paths, expected, mine, Skipped: false, Interrupted: true, clock.Elapsed.TotalSeconds);
            frames.Add(new FrameOutputs(f, [.. Expected(request, folder).Select(e => Hashed(e, folder))]));
        }
        PartManifest manifest = expected with { Frames = frames };
        manifest.Write(paths.Manifest);
        return new FramePartOutcome(paths, manifest, mine, Skipped: false, Interrupted: false, clock.Elapsed.TotalSeconds);
    }

    private static void Refuse(RenderRequest r, FrameRange sequence, TaskSlot slot)
    {
        if (slot.Count > sequence.Count)
            throw new UsageException($"--split frames gives each task whole frames, so at most {sequence.Count} tasks for frames {sequence} (got {slot.Count}); use fewer tasks, or split each frame with --split tiles.");
        if (r.OutputPng == RenderRequest.StandardOutput) throw new UsageException("a frames part writes numbered PNG files, so -o must name a file such as shot.png (frames shot.0001.png, …), not -.");
        if (r.StatsJson is not null) throw new UsageException("--stats reports one render's counters and timings, which no merge can reproduce: drop it from a split render (each part prints its frames and time unless -q).");
        if (r.DebugPixels.Count > 0 || r.OverlayPng is not null || r.Polylines is not null)
            throw new UsageException("--debug-pixel, --overlay and --polylines record single rays of one render; render them without --task-index.");
        if (r.TimeBudgetSeconds is not null)
            throw new UsageException("--time-budget makes the image depend on the machine's speed; a split render needs every frame complete, so drop it.");
        if (r.Threads < 1) throw new UsageException($"--threads must be at least 1 (got {r.Threads}).");
    }

    /// <summary>The files one frame's request writes, by role, with paths relative to the manifest's folder (no hashes yet).</summary>
    private static List<FrameFile> Expected(RenderRequest r, string folder)
    {
        string Relative(string path) => Path.GetRelativePath(folder, Path.GetFullPath(path));
        var files = new List<FrameFile> { new(FrameFile.PngRole, Relative(r.OutputPng), 0, "") };
        if (r.OutputLinear is { } linear) files.Add(new(FrameFile.LinearRole, Relative(linear), 0, ""));
        foreach (var (name, path) in r.Aovs.OrderBy(a => a.Key, StringComparer.Ordinal)) files.Add(new(FrameFile.AovRolePrefix + name, Relative(path), 0, ""));
        return files;
    }

    private static FrameFile Hashed(FrameFile f, string folder)
    {
        string path = Path.Combine(folder, f.Path);
        return f with { Bytes = new FileInfo(path).Length, Sha256 = Sha256Of(path) };
    }

    /// <summary>The lower-case hex SHA-256 of a file.</summary>
    internal static string Sha256Of(string path)
    {
        using var stream = File.OpenRead(path);
        return Convert.ToHexString(SHA256.HashData(stream)).ToLowerInvariant();
    }

    /// <summary>The manifest on disk when it describes this very part and every file it lists is intact.</summary>
    private static PartManifest? Complete(PartPaths paths, PartManifest expected, string folder)
    {
        if (!File.Exists(paths.Manifest)) return null;
        PartManifest found;
        try { found = PartManifest.Read(paths.Manifest); }
        catch (UsageException) { return null; }
        if (found.FirstDifference(expected) is not null || found.TaskIndex != expected.TaskIndex || found.RangeStart != expected.RangeStart
            || found.RangeEnd != expected.RangeEnd || found.Frames is not { } frames || frames.Count != expected.Frames!.Count) return null;
        for (int i = 0; i < frames.Count; i++)
        {
            FrameOutputs have = frames[i], want = expected.Frames[i];
            if (have.Frame != want.Frame || have.Files.Count != want.Files.Count) return null;
            for (int k = 0; k < have.Files.Count; k++)
                if (have.Files[k].Role != want.Files[k].Role || have.Files[k].Path != want.Files[k].Path || !Intact(have.Files[k], folder)) return null;
        }
        return found;
    }

    /// <summary>True when the file is on disk with the length and SHA-256 its manifest recorded.</summary>
    internal static bool Intact(FrameFile f, string folder)
    {
        string path = Path.Combine(folder, f.Path);
        return File.Exists(path) && new FileInfo(path).Length == f.Bytes && Sha256Of(path) == f.Sha256;
    }

    private static PartManifest Describe(RenderRequest request, EffectiveConfig config, TaskSlot slot, FrameRange sequence, double fps,
        FrameRange mine, List<FrameOutputs> frames)
    {
        var scene = config.Scene;
        return new PartManifest
        {
            Software = $"{HeadlessRenderer.Software} {HeadlessRenderer.Version}",
            Scene = Path.GetFileName(request.ScenePath), ScenePath = Path.GetFullPath(request.ScenePath),
            SceneSha256 = config.Values["scene.sha256"], ConfigHash = config.Hash,
            Split = "frames", TaskIndex = slot.Index, TaskCount = slot.Count,
            RangeStart = mine.First, RangeEnd = mine.Last + 1,
            Width = scene.Camera.Width, Height = scene.Camera.Height, SamplesPerPixel = Math.Max(1, scene.Camera.SamplesPerPixel),
            Exposure = scene.Render.Exposure,
            RefinePixelBudget = scene.Render.RefinePixelBudget, RefineRowBudget = (long)scene.Render.RefineFrameBudgetPerPixel * scene.Camera.Width,
            BudgetFallbacks = 0,
            // The sequence's provenance less the frame number, which each frame's PNG records for itself.
            PngText = Provenance.Entries(config, request with { Frame = null }, scene.Camera.Height).Select(kv => new[] { kv.Key, kv.Value }).ToList(),
            ConfigValues = new Dictionary<string, string>(config.Values),
            Runtime = RuntimeFingerprint.Current,
            PartFile = "", PartBytes = 0, PartSha256 = "",
            SequenceFirst = sequence.First, SequenceLast = sequence.Last, FramesPerSecond = fps, Frames = frames,
        };
    }
}
