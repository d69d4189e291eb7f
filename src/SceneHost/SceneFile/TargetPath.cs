using System.Collections.Generic;
using System.Text.RegularExpressions;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>One step of a track target: a key, optionally followed by a selector of an array element.</summary>
/// <param name="Key">The object key.</param>
/// <param name="Selector">Null, or the element of the key's array: an index (<c>0</c>) or the element's "name".</param>
internal sealed record TargetStep(string Key, string? Selector);

/// <summary>
/// An animation track's target: keys joined by dots, each optionally followed by <c>[index]</c> or <c>[name]</c> to
/// pick an element of an array (<c>camera.fovY</c>, <c>fields[lens].transform.position</c>, <c>objects[0].center</c>).
/// </summary>
internal static partial class TargetPath
{
    public const string Fix = "write keys joined by dots, an array element as [index] or [name]: e.g. \"camera.position\" or \"fields[lens].transform.rotation\"";

    /// <summary>Scene keys a track cannot animate: they are not numbers, or they say what the file is.</summary>
    private static readonly HashSet<string> Fixed = ["$schema", "format", "name", "animation"];

    [GeneratedRegex(@"^(?<key>[A-Za-z_$][A-Za-z0-9_$]*)(\[(?<sel>[^\[\]]+)\])?$")]
    private static partial Regex Step();

    /// <summary>The steps, or null when the syntax is wrong (<see cref="Problem"/> says why).</summary>
    public static IReadOnlyList<TargetStep>? Parse(string target)
    {
        var steps = new List<TargetStep>();
        foreach (string part in target.Split('.'))
        {
            Match m = Step().Match(part);
            if (!m.Success) return null;
            steps.Add(new TargetStep(m.Groups["key"].Value, m.Groups["sel"].Success ? m.Groups["sel"].Value : null));
        }
        return steps;
    }

    public static string? Problem(string target)
    {
        if (Parse(target) is not { } steps) return "is not a key path";
        if (Fixed.Contains(steps[0].Key)) return $"names '{steps[0].Key}', which cannot be animated";
        if (steps[^1].Selector is not null) return "ends in an array element; name the numeric key inside it, e.g. \"objects[ball].center\"";
        return null;
    }
}
