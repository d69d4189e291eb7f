using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Runtime.InteropServices;
using System.Threading;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// Joins the parts of a split render into the files one machine would have written, byte for byte: tiles are copied into
/// their rows; sample ranges are added pixel by pixel in sample order from 0.0, the additions <see cref="FilmBuffer"/>
/// makes, and divided by the count as it does. The parts are read one after another, each streamed section by section
/// (a sample plane in 64 Ki-value chunks), so memory is one film (the arrays the encoders take) and time is linear in
/// the pixels (times the samples, for a samples split). Frames parts hold finished frames: <see cref="FramePartMerger"/>
/// checks and gathers them.
/// </summary>
public static class PartMerger
{
    private const int ChunkValues = 1 << 16;

    /// <summary>Merges and writes the outputs as a set; returns their paths.</summary>
    /// <exception cref="UsageException">Parts missing, mismatched, damaged, or a samples split that cannot be exact.</exception>
    /// <exception cref="OutputException">An output cannot be written; none was changed.</exception>
    public static IReadOnlyList<string> Run(MergeRequest request, CancellationToken cancellation = default)
    {
        if (request.Parts.Count == 0) throw new UsageException("give the part manifests to merge (e.g. shot.part*.json).");
        CheckOutputs(request);
        var paths = request.Parts.Select(PartPaths.ManifestOf).Distinct(StringComparer.Ordinal).ToList();
        WaitFor(paths, request.WaitSeconds, request.Log, cancellation);
        List<(string Path, PartManifest Manifest)> parts = paths.Select(p => (p, PartManifest.Read(p))).ToList();
        (string refPath, PartManifest reference) = parts[0];
        foreach (var (path, m) in parts.Skip(1))
            if (reference.FirstDifference(m) is { } d)
                throw new UsageException($"part '{path}' does not belong to the render of '{refPath}': its {d.Field} is '{Shorten(d.Theirs)}', not '{Shorten(d.Mine)}'. Merge parts rendered from the same scene, settings and kind of machine.");
        CheckComplete(parts, refPath, reference);
        parts.Sort((a, b) => a.Manifest.TaskIndex.CompareTo(b.Manifest.TaskIndex));
        if (reference.Split == "frames") return FramePartMerger.Run(parts, request);

        var film = new FilmBuffer(reference.Width, reference.Height);
        if (reference.Split == "tiles") foreach (var (path, m) in parts) ReadTiles(path, m, film);
        else MergeSamples(parts, film);

        using var set = new OutputSet();
        var tone = new ToneMapSettings(reference.Exposure, request.ToneCurve);
        byte[] rgb = ToneMapper.Map(film.Radiance, tone, out _);
        var text = reference.PngText.Select(t => new KeyValuePair<string, string>(t[0], t[1])).ToList();
        set.Add(request.OutputPng, PngEncoder.Encode(rgb, film.Width, film.Height, 3, Provenance.ForPng(text, request.ToneCurve)));
        if (request.OutputLinear is { } linear)
            set.Add(linear, LayeredImage.IsSupported(linear)
                ? LayeredImage.Encoder(linear, film, request.Aovs.Keys.Concat(request.EmbeddedAovs).Distinct(StringComparer.Ordinal).OrderBy(a => a, StringComparer.Ordinal).ToList(),
                    text, reference.ConfigValues, request.ExrSampleType)
                : LinearImageWriter.Encoder(linear, film.Radiance, film.Width, film.Height, text));
        foreach (var (name, path) in request.Aovs.OrderBy(a => a.Key, StringComparer.Ordinal)) set.Add(path, AovWriter.Encoder(name, film));
        set.Commit();
        return set.Paths.ToList();
    }

    private static void CheckOutputs(MergeRequest r)
    {
        var outputs = new List<string> { r.OutputPng };
        if (r.OutputLinear is not null) outputs.Add(r.OutputLinear);
        outputs.AddRange(r.Aovs.Values);
        foreach (string o in outputs) OutputPathCheck.EnsureWritable(o);
        var twice = outputs.GroupBy(OutputPathCheck.Target, StringComparer.Ordinal).FirstOrDefault(g => g.Count() > 1);
        if (twice is not null) throw new UsageException($"two outputs would both be written to '{twice.Key}'; give each output its own path.");
        if (!r.OutputPng.EndsWith(".png", StringComparison.OrdinalIgnoreCase)) throw new UsageException($"-o '{r.OutputPng}' must end in .png (the merge writes the 8-bit PNG; float images go to --linear).");
        if (r.OutputLinear is { } l && !LinearImageWriter.IsSupported(l) && !LayeredImage.IsSupported(l)) throw new UsageException($"linear image '{l}' must end in .pfm, .hdr, .exr or .fits.");
        if (r.EmbeddedAovs.Count > 0 && (r.OutputLinear is not { } layered || !LayeredImage.IsSupported(layered)))
            throw new UsageException($"--aov {r.EmbeddedAovs[0]} without a file stores the AOV inside the linear image, which must then be an .exr or .fits (--linear FILE.exr); or give it a file.");
        foreach (string name in r.EmbeddedAovs)
            if (FilmAovs.Find(name) is null) throw new UsageException(FilmAovs.UnknownMessage(name));
        foreach (var (name, path) in r.Aovs)
        {
            if (FilmAovs.Find(name) is null) throw new UsageException(FilmAovs.UnknownMessage(name));
            if (!path.EndsWith(".npy", StringComparison.OrdinalIgnoreCase)) throw new UsageException($"--aov {name} '{path}' must end in .npy (AOVs are NumPy arrays).");
        }
    }

    private static void WaitFor(List<string> paths, double seconds, Action<string>? log, CancellationToken cancellation)
    {
        var deadline = DateTime.UtcNow.AddSeconds(Math.Max(0, seconds));
        bool told = false;
        while (true)
        {
            var absent = paths.Where(p => !File.Exists(p)).ToList();
            if (absent.Count == 0) return;
            if (DateTime.UtcNow >= deadline || cancellation.IsCancellationRequested)
                throw new UsageException($"{Count(absent.Count, "part manifest")} not found{(seconds > 0 ? string.Create(CultureInfo.InvariantCulture, $" after waiting {seconds:G} s") : "")}: {string.Join(", ", absent)}. Render those parts first (a part's manifest is written when it completes).");
            if (!told) { log?.Invoke($"waiting for {Count(absent.Count, "part")} to complete…"); told = true; }
            cancellation.WaitHandle.WaitOne(TimeSpan.FromSeconds(Math.Min(2, seconds)));
        }
    }

    private static void CheckComplete(List<(string Path, PartManifest Manifest)> parts, string refPath, PartManifest reference)
    {
        int n = reference.TaskCount;
        var seen = new Dictionary<int, string>();
        foreach (var (path, m) in parts)
        {
            if (m.TaskIndex < 0 || m.TaskIndex >= n) throw new UsageException($"part '{path}' says it is part {m.TaskIndex} of {n}, which does not exist.");
            if (!seen.TryAdd(m.TaskIndex, path)) throw new UsageException($"part {m.TaskIndex} of {n} is given twice: '{seen[m.TaskIndex]}' and '{path}'.");
            if (Expected(m, m.TaskIndex) != new PartRange(m.RangeStart, m.RangeEnd))
                throw new UsageException($"part '{path}' covers {m.Split} {m.RangeStart}..{m.RangeEnd}, not the range part {m.TaskIndex} of {n} renders; it was edited or written by another program.");
        }
        var missing = Enumerable.Range(0, n).Where(i => !seen.ContainsKey(i)).ToList();
        if (missing.Count == 0) return;
        string Holds(int i) => reference.Split == "frames" ? $"frames {Expected(reference, i).Start}..{Expected(reference, i).End - 1}, " : "";
        string names = string.Join(", ", missing.Take(8).Select(i => $"{i} ({Holds(i)}{PartPaths.Sibling(refPath, i, n)})")) + (missing.Count > 8 ? $" and {missing.Count - 8} more" : "");
        throw new UsageException($"{Count(missing.Count, "part")} of {n} missing: {names}. Render {(missing.Count == 1 ? "it" : "them")} (render … --task-index I --task-count {n}) or pass {(missing.Count == 1 ? "its" : "their")} manifest{(missing.Count == 1 ? "" : "s")} too.");
    }

    /// <summary>The rows, sample indices or frame numbers part <paramref name="index"/> of the manifest's render must cover.</summary>
    private static PartRange Expected(PartManifest m, int index)
    {
        if (m.Split != "frames") return PartRange.Of(index, m.TaskCount, m.Split == "tiles" ? m.Height : m.SamplesPerPixel);
        var frames = FramePartRenderer.FramesOf(index, m.TaskCount, new Animation.FrameRange(m.SequenceFirst!.Value, m.SequenceLast!.Value));
        return new PartRange(frames.First, frames.Last + 1);
    }

    private static void ReadTiles(string manifestPath, PartManifest m, FilmBuffer film)
    {
        using var reader = Open(manifestPath, m);
        var channels = new[] { FilmChannels.RadianceChannel }.Concat(FilmChannels.FirstSample).Concat(FilmChannels.AllSamples).ToDictionary(c => c.Name);
        var done = new HashSet<string>();
        while (reader.Next() is { } section)
        {
            if (!channels.TryGetValue(section.Name, out var c) || !done.Add(section.Name)) throw reader.Damaged($"unexpected section '{section.Name}'");
            long perRow = (long)m.Width * c.Components;
            if (section.ElementBytes != c.ElementBytes || section.Count != perRow * m.RangeLength()) throw reader.Damaged($"section '{section.Name}' has the wrong size");
            reader.Fill(c.Bytes(film).Slice((int)(m.RangeStart * perRow * c.ElementBytes), (int)(section.Count * c.ElementBytes)));
        }
        if (done.Count != channels.Count) throw reader.Damaged($"sections missing: {string.Join(", ", channels.Keys.Except(done))}");
        Verify(reader, m);
    }

    private static void MergeSamples(List<(string Path, PartManifest Manifest)> parts, FilmBuffer film)
    {
        int pixels = film.Width * film.Height;
        double[] sums = new double[pixels * 3];
        double[] chunk = new double[ChunkValues];
        int[] ints = new int[pixels];
        foreach (var (path, m) in parts)
        {
            using var reader = Open(path, m);
            var firstSample = FilmChannels.FirstSample.ToDictionary(c => c.Name);
            int samples = 0, aovs = 0;
            var totals = new HashSet<string>();
            while (reader.Next() is { } s)
            {
                if (s.Name == FilmChannels.Sample)
                {
                    if (s.ElementBytes != sizeof(double) || s.Count != sums.Length) throw reader.Damaged("a sample section has the wrong size");
                    for (int at = 0; at < sums.Length; at += ChunkValues)
                    {
                        int n = Math.Min(ChunkValues, sums.Length - at);
                        reader.Fill(MemoryMarshal.AsBytes(chunk.AsSpan(0, n)));
                        // One addition per sample in sample order, from 0.0: FilmBuffer.AddSample's arithmetic.
                        for (int i = 0; i < n; i++) sums[at + i] += chunk[i];
                    }
                    samples++;
                }
                else if (firstSample.TryGetValue(s.Name, out var c) && m.RangeStart == 0)
                {
                    if (s.ElementBytes != c.ElementBytes || s.Count != (long)pixels * c.Components) throw reader.Damaged($"section '{s.Name}' has the wrong size");
                    reader.Fill(c.Bytes(film));
                    aovs++;
                }
                else if ((s.Name == FilmChannels.Refinements || s.Name == FilmChannels.SampleCount) && totals.Add(s.Name))
                {
                    if (s.ElementBytes != sizeof(int) || s.Count != pixels) throw reader.Damaged($"section '{s.Name}' has the wrong size");
                    reader.Fill(MemoryMarshal.AsBytes(ints.AsSpan()));
                    int[] target = s.Name == FilmChannels.Refinements ? film.RefinedSegments : film.SampleCount;
                    for (int p = 0; p < pixels; p++) target[p] += ints[p];
                }
                else throw reader.Damaged($"unexpected section '{s.Name}'");
            }
            if (samples != m.RangeLength() || totals.Count != 2 || aovs != (m.RangeStart == 0 ? firstSample.Count : 0))
                throw reader.Damaged("sections are missing");
            Verify(reader, m);
        }
        CheckBudgets(parts, film);
        for (int p = 0; p < pixels; p++)
        {
            int n = film.SampleCount[p];
            if (n == 0) continue;
            int o = p * 3;
            film.Radiance[o] = (float)(sums[o] / n);
            film.Radiance[o + 1] = (float)(sums[o + 1] / n);
            film.Radiance[o + 2] = (float)(sums[o + 2] / n);
        }
    }

    /// <summary>
    /// Curved-hit refinement spends per-pixel and per-row budgets across samples, and a part starts with full budgets. When
    /// no part fell back and the summed counts stay within the budgets, one machine would never have run out either, so
    /// it made the same choices for every segment; otherwise the merged image could differ, and the merge refuses.
    /// </summary>
    private static void CheckBudgets(List<(string Path, PartManifest Manifest)> parts, FilmBuffer film)
    {
        const string fix = "use --split tiles (exact for every scene) or raise the budgets (--set softgate.maxProbesPerPixel=…, softgate.frameBudgetPerPixel=…)";
        if (parts.FirstOrDefault(p => p.Manifest.BudgetFallbacks > 0) is { Path: not null } spent)
            throw new UsageException($"part '{spent.Path}' ran out of curved-hit refinement budget ({spent.Manifest.BudgetFallbacks} segments fell back to chord tests), and how much budget a sample finds depends on the samples before it, so a samples split cannot reproduce this render: {fix}.");
        PartManifest m = parts[0].Manifest;
        for (int y = 0; y < film.Height; y++)
        {
            long row = 0;
            for (int x = 0; x < film.Width; x++)
            {
                int refined = film.RefinedSegments[y * film.Width + x];
                if (refined > m.RefinePixelBudget)
                    throw new UsageException($"pixel {x},{y} refined {refined} segments over all parts, more than its budget of {m.RefinePixelBudget}, so one machine would have run out where the parts did not: {fix}.");
                row += refined;
            }
            if (row > m.RefineRowBudget)
                throw new UsageException($"row {y} refined {row} segments over all parts, more than its budget of {m.RefineRowBudget}, so one machine would have run out where the parts did not: {fix}.");
        }
    }

    private static PartFile.Reader Open(string manifestPath, PartManifest m)
    {
        string data = Path.Combine(Path.GetDirectoryName(Path.GetFullPath(manifestPath))!, m.PartFile);
        if (!File.Exists(data)) throw new UsageException($"part file '{data}' named by '{manifestPath}' is missing; render part {m.TaskIndex} again.");
        if (new FileInfo(data).Length != m.PartBytes) throw new UsageException($"part file '{data}' is not the one its manifest describes (its length differs); render part {m.TaskIndex} again.");
        return new PartFile.Reader(data);
    }

    private static void Verify(PartFile.Reader reader, PartManifest m)
    {
        if (reader.Sha256() != m.PartSha256) throw reader.Damaged("its SHA-256 differs from its manifest's");
    }

    private static int RangeLength(this PartManifest m) => m.RangeEnd - m.RangeStart;

    private static string Count(int n, string what) => n == 1 ? $"1 {what}" : $"{n} {what}s";

    private static string Shorten(string s) => s.Length <= 80 ? s : s[..77] + "…";
}
