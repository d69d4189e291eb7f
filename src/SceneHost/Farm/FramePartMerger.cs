using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost.Animation;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// The merge of a <c>--split frames</c> render (<see cref="FramePartRenderer"/>): checks that every frame of the sequence
/// is listed once, by the part that must hold it, and that each of its files is the one that part wrote (length and
/// SHA-256), then copies the frames to the merge's numbered outputs unchanged, so each is byte for byte the frame a
/// one-machine <c>render --frames</c> writes. Nothing is written unless every frame checks out.
/// </summary>
internal static class FramePartMerger
{
    /// <summary>Parts already matched (shared fields), complete and sorted by task index.</summary>
    public static IReadOnlyList<string> Run(List<(string Path, PartManifest Manifest)> parts, MergeRequest request)
    {
        if (request.EncodingOptionsGiven.Count > 0)
            throw new UsageException($"{request.EncodingOptionsGiven[0]} shapes how a merge encodes the image, but frames parts encode their frames themselves: give it to the parts' render.");
        if (request.EmbeddedAovs.Count > 0)
            throw new UsageException($"--aov {request.EmbeddedAovs[0]} without a file asks the merge to build a layered image, but frames parts write their frames' files themselves: give --aov to the parts' render.");
        var copies = new List<(string From, string To)>();
        foreach (var (path, m) in parts)
        {
            string folder = Path.GetDirectoryName(Path.GetFullPath(path))!;
            List<FrameOutputs> frames = m.Frames!;
            if (frames.Count != m.RangeEnd - m.RangeStart || frames.Where((f, i) => f.Frame != m.RangeStart + i).Any())
                throw new UsageException($"part '{path}' lists frames {string.Join(", ", frames.Select(f => f.Frame))}, not {m.RangeStart}..{m.RangeEnd - 1}; it was edited or written by another program: render part {m.TaskIndex} again.");
            foreach (FrameOutputs frame in frames)
            {
                foreach (FrameFile file in frame.Files)
                    if (!FramePartRenderer.Intact(file, folder))
                        throw new UsageException($"frame {frame.Frame}'s {file.Role} file '{Path.Combine(folder, file.Path)}' {(File.Exists(Path.Combine(folder, file.Path)) ? "has changed since" : "is missing, though")} part {m.TaskIndex} wrote it ('{path}'); render part {m.TaskIndex} again (a re-run sees its files no longer match and renders it).");
                copies.Add((Source(frame, FrameFile.PngRole, folder, "PNG", "", path), Numbered(request.OutputPng, frame.Frame)));
                if (request.OutputLinear is { } linear)
                {
                    string from = Source(frame, FrameFile.LinearRole, folder, "linear image", ": render the parts with --linear FILE, or drop --linear", path);
                    if (!string.Equals(Path.GetExtension(from), Path.GetExtension(linear), StringComparison.OrdinalIgnoreCase))
                        throw new UsageException($"--linear '{linear}' is a {Path.GetExtension(linear)} file, but the parts wrote {Path.GetExtension(from)} frames ('{from}'); a frames merge copies frames, so give --linear a {Path.GetExtension(from)} name.");
                    copies.Add((from, Numbered(linear, frame.Frame)));
                }
                foreach (var (name, aov) in request.Aovs.OrderBy(a => a.Key, StringComparer.Ordinal))
                    copies.Add((Source(frame, FrameFile.AovRolePrefix + name, folder, $"{name} AOV", $": render the parts with --aov {name}=FILE.npy, or drop it", path), Numbered(aov, frame.Frame)));
            }
        }
        var written = new List<string>();
        foreach (var (from, to) in copies)
        {
            if (!string.Equals(Path.GetFullPath(from), Path.GetFullPath(to), StringComparison.Ordinal))
                AtomicFileWriter.Write(to, s => { using var source = File.OpenRead(from); source.CopyTo(s); });
            written.Add(to);
        }
        return written;
    }

    private static string Source(FrameOutputs frame, string role, string folder, string what, string fix, string manifest) =>
        frame.Files.FirstOrDefault(f => f.Role == role) is { } file ? Path.Combine(folder, file.Path)
            : throw new UsageException($"the parts wrote no {what} for frame {frame.Frame} ('{manifest}'){fix}.");

    private static string Numbered(string path, int frame)
    {
        try { return FramePattern.Apply(path, frame); }
        catch (ArgumentException e) { throw new UsageException(e.Message); }
    }
}
