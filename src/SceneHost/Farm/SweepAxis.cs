using System;
using System.Collections.Generic;
using System.Linq;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// One <c>--vary KEY=V1,V2,…</c> of a sweep: a <c>--set</c> key (research settings and <c>metric.KEY</c>) or one of the
/// camera keys that <see cref="SceneVariant"/> applies to a copy of the scene.
/// </summary>
public sealed record SweepAxis(string Key, IReadOnlyList<string> Values)
{
    /// <exception cref="UsageException">Not KEY=V1,V2,…, or a value list with an empty or repeated entry.</exception>
    public static SweepAxis Parse(string text)
    {
        int eq = text.IndexOf('=');
        if (eq <= 0 || eq == text.Length - 1)
            throw new UsageException($"--vary '{text}' must look like KEY=V1,V2,… (e.g. metric.spin=0,0.5,0.9 or camera.inclination=30,60,85).");
        string key = text[..eq].Trim();
        string[] values = text[(eq + 1)..].Split(',').Select(v => v.Trim()).ToArray();
        if (values.Any(v => v.Length == 0)) throw new UsageException($"--vary {key}: a value in '{text[(eq + 1)..]}' is empty.");
        if (values.Distinct(StringComparer.Ordinal).Count() != values.Length) throw new UsageException($"--vary {key}: a value is listed twice.");
        return new SweepAxis(key, values);
    }

    /// <summary>
    /// Every combination, the first axis varying slowest (nested loops in the order the axes were given): point i's values
    /// in axis order.
    /// </summary>
    public static IReadOnlyList<string[]> Expand(IReadOnlyList<SweepAxis> axes)
    {
        IEnumerable<string[]> points = [[]];
        foreach (SweepAxis axis in axes) points = points.SelectMany(p => axis.Values.Select(v => (string[])[.. p, v]));
        return points.ToList();
    }
}
