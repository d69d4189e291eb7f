using System;
using System.Globalization;
using System.IO;

namespace XPrimeRay.SceneHost.Animation;

/// <summary>
/// The file a frame of a sequence goes to. A name holding one run of <c>#</c> gets the frame number there, padded with
/// zeros to the run's length (<c>shot.###.png</c> → <c>shot.007.png</c>); any other name gets <c>.NNNN</c>, the frame
/// padded to four digits, before its extension (<c>shot.png</c> → <c>shot.0007.png</c>). A frame number wider than the
/// padding is written in full, so names never collide.
/// </summary>
public static class FramePattern
{
    /// <summary>Zeros a frame number is padded to when the name has no <c>#</c> run.</summary>
    public const int DefaultDigits = 4;

    /// <summary>The path of <paramref name="frame"/>'s file.</summary>
    /// <exception cref="ArgumentException">The file name holds more than one run of <c>#</c>.</exception>
    public static string Apply(string path, int frame)
    {
        string name = Path.GetFileName(path), folder = path[..^name.Length];
        int first = name.IndexOf('#'), end = first;
        while (end < name.Length && end >= 0 && name[end] == '#') end++;
        if (first >= 0)
        {
            if (name.IndexOf('#', end) >= 0) throw new ArgumentException($"'{path}' holds more than one run of '#'; mark the frame number's place once (shot.####.png).");
            return folder + name[..first] + Digits(frame, end - first) + name[end..];
        }
        string extension = Path.GetExtension(name);
        return folder + name[..^extension.Length] + "." + Digits(frame, DefaultDigits) + extension;
    }

    /// <summary>The ffmpeg image-sequence pattern (<c>%04d</c>) of <paramref name="path"/>'s frames, valid when every frame
    /// number fits the padding (<see cref="FitsPadding"/>).</summary>
    public static string FfmpegPattern(string path)
    {
        string name = Path.GetFileName(path), folder = path[..^name.Length];
        int first = name.IndexOf('#');
        string escaped(string s) => s.Replace("%", "%%");
        if (first >= 0)
        {
            int end = first;
            while (end < name.Length && name[end] == '#') end++;
            return escaped(folder + name[..first]) + $"%0{end - first}d" + escaped(name[end..]);
        }
        string extension = Path.GetExtension(name);
        return escaped(folder + name[..^extension.Length]) + $".%0{DefaultDigits}d" + escaped(extension);
    }

    /// <summary>True when <paramref name="frame"/> takes no more digits than <paramref name="path"/>'s padding.</summary>
    public static bool FitsPadding(string path, int frame)
    {
        string name = Path.GetFileName(path);
        int first = name.IndexOf('#'), width = DefaultDigits;
        if (first >= 0) { int end = first; while (end < name.Length && name[end] == '#') end++; width = end - first; }
        return frame.ToString(CultureInfo.InvariantCulture).Length <= width;
    }

    private static string Digits(int frame, int width) => frame.ToString(CultureInfo.InvariantCulture).PadLeft(width, '0');
}
