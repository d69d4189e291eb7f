using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text.Json;
using System.Text.Json.Serialization;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// What a part is (its scene, configuration, range and machine) and where its data is: the JSON written beside the part file
/// once the part file is complete, so a manifest on disk always means a finished part.
/// </summary>
public sealed record PartManifest
{
    public const string FormatName = "xprimeray-part/1";

    public string Format { get; init; } = FormatName;
    public required string Software { get; init; }
    /// <summary>The scene file's name (the PNG's Source) and its path as the part saw it.</summary>
    public required string Scene { get; init; }
    public required string ScenePath { get; init; }
    public required string SceneSha256 { get; init; }
    public required string ConfigHash { get; init; }
    public required string Split { get; init; }
    public required int TaskIndex { get; init; }
    public required int TaskCount { get; init; }
    /// <summary>The rows (tiles), sample indices (samples) or frame numbers (frames) of this part, half-open.</summary>
    public required int RangeStart { get; init; }
    public required int RangeEnd { get; init; }
    public required int Width { get; init; }
    public required int Height { get; init; }
    public required int SamplesPerPixel { get; init; }
    /// <summary>The scene's exposure, which the PNG's tone mapping multiplies by.</summary>
    public required double Exposure { get; init; }
    /// <summary>Curved-hit refinement budgets (per pixel; per row) that a samples merge checks were never exhausted.</summary>
    public required int RefinePixelBudget { get; init; }
    public required long RefineRowBudget { get; init; }
    /// <summary>Segments this part tested by their chord because a refinement budget was spent.</summary>
    public required long BudgetFallbacks { get; init; }
    /// <summary>The PNG text chunks of the whole image, as a one-machine render writes them.</summary>
    public required List<string[]> PngText { get; init; }
    /// <summary>The effective configuration's values (one FITS card each, when the merge writes a .fits).</summary>
    public required Dictionary<string, string> ConfigValues { get; init; }
    public required RuntimeFingerprint Runtime { get; init; }
    /// <summary>The part file's name (in the manifest's folder), length and SHA-256.</summary>
    public required string PartFile { get; init; }
    public required long PartBytes { get; init; }
    public required string PartSha256 { get; init; }
    /// <summary>Frames split: the whole sequence's first and last frame (both included) and the shot's frame rate.</summary>
    public int? SequenceFirst { get; init; }
    public int? SequenceLast { get; init; }
    public double? FramesPerSecond { get; init; }
    /// <summary>Frames split: the frames this part wrote, each with its output files (it has no part file).</summary>
    public List<FrameOutputs>? Frames { get; init; }

    /// <summary>The fields two parts of one render must share, named as the merge's messages name them.</summary>
    public IEnumerable<(string Field, string Value)> Shared()
    {
        var inv = CultureInfo.InvariantCulture;
        yield return ("format", Format);
        yield return ("software", Software);
        yield return ("sceneSha256", SceneSha256);
        yield return ("configHash", ConfigHash);
        yield return ("split", Split);
        yield return ("taskCount", TaskCount.ToString(inv));
        yield return ("width", Width.ToString(inv));
        yield return ("height", Height.ToString(inv));
        yield return ("samplesPerPixel", SamplesPerPixel.ToString(inv));
        yield return ("exposure", Exposure.ToString("R", inv));
        yield return ("pngText", string.Join("\n", PngText.ConvertAll(t => string.Join("=", t))));
        yield return ("frames", SequenceFirst is { } first ? string.Create(inv, $"{first}..{SequenceLast} at {FramesPerSecond:R} fps") : "");
        foreach (var f in Runtime.Compared()) yield return f;
    }

    /// <summary>The first shared field in which <paramref name="other"/> differs from this manifest, or null.</summary>
    public (string Field, string Mine, string Theirs)? FirstDifference(PartManifest other)
    {
        using var mine = Shared().GetEnumerator();
        using var theirs = other.Shared().GetEnumerator();
        while (mine.MoveNext() && theirs.MoveNext())
            if (mine.Current.Value != theirs.Current.Value) return (mine.Current.Field, mine.Current.Value, theirs.Current.Value);
        return null;
    }

    public void Write(string path) => AtomicFileWriter.Write(path, s => JsonSerializer.Serialize(s, this, PartManifestJson.Default.PartManifest));

    /// <summary>Reads a manifest; a file that is not one is refused with its path.</summary>
    /// <exception cref="UsageException">Missing, unreadable or not a part manifest.</exception>
    public static PartManifest Read(string path)
    {
        string text;
        try { text = File.ReadAllText(path); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { throw new UsageException($"cannot read part manifest '{path}': {e.Message}"); }
        PartManifest? m;
        try { m = JsonSerializer.Deserialize(text, PartManifestJson.Default.PartManifest); }
        catch (JsonException e) { throw new UsageException($"'{path}' is not a part manifest ({e.Message}); pass the .json files that `render --task-index` wrote."); }
        if (m is null || m.Format != FormatName)
            throw new UsageException($"'{path}' is not a part manifest of format {FormatName} (its format is '{m?.Format}').");
        string? wrong = m.Width is < 1 or > 16384 || m.Height is < 1 or > 16384 ? "width and height must be in 1..16384"
            : m.SamplesPerPixel < 1 || m.TaskCount < 1 ? "samplesPerPixel and taskCount must be at least 1"
            : m.Split is not ("tiles" or "samples" or "frames") ? $"split '{m.Split}' is not tiles, samples or frames"
            : m.Split == "frames" && (m.SequenceFirst is null || m.SequenceLast is null || m.FramesPerSecond is null || m.Frames is null)
                ? "a frames part must give sequenceFirst, sequenceLast, framesPerSecond and frames"
            : m.Split == "frames" && !(m.SequenceLast >= m.SequenceFirst && m.SequenceLast - m.SequenceFirst + 1 >= m.TaskCount)
                ? "its sequence must hold at least one frame per task"
            : m.PngText.Exists(t => t is not { Length: 2 }) ? "every pngText entry must be a [key, value] pair"
            : null;
        if (wrong is not null) throw new UsageException($"part manifest '{path}' is damaged: {wrong}; render that part again.");
        return m;
    }
}
