using System.Globalization;

namespace XPrimeRay.SceneHost.Animation;

/// <summary>The frames <see cref="First"/>..<see cref="Last"/> of a sequence render, both included.</summary>
public readonly record struct FrameRange(int First, int Last)
{
    /// <summary>How many frames the range holds.</summary>
    public int Count => Last - First + 1;

    /// <summary>Reads <c>A..B</c> or a single frame <c>N</c>; null with <paramref name="problem"/> set when the text is not one.</summary>
    public static FrameRange? Parse(string text, out string? problem)
    {
        problem = null;
        string[] parts = text.Trim().Split("..");
        if (parts.Length is 1 or 2 && Frame(parts[0]) is { } a && Frame(parts[^1]) is { } b)
        {
            if (b >= a) return new FrameRange(a, b);
            problem = $"--frames {text}: the last frame ({b}) comes before the first ({a}); write A..B with A ≤ B.";
            return null;
        }
        problem = $"--frames '{text}' must be A..B (whole frame numbers, both included, e.g. 1..96) or one frame N.";
        return null;
    }

    private static int? Frame(string s) =>
        int.TryParse(s, NumberStyles.None, CultureInfo.InvariantCulture, out int f) ? f : null;

    public override string ToString() => $"{First}..{Last}";
}
