using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Animation;

/// <summary>
/// One animated scene value: the scene-file key it replaces (<see cref="Target"/>, e.g. <c>camera.position</c> or
/// <c>fields[lens].transform.rotation</c>), its keys in increasing frame order, and how it moves between them.
/// </summary>
public sealed record AnimationTrack(string Target, Interpolation Interpolation, IReadOnlyList<Keyframe> Keys, Double3 Center)
{
    /// <summary>
    /// The value at <paramref name="frame"/>: a key's own value at its frame, interpolated between keys, and the first
    /// (last) key's value before (after) them.
    /// </summary>
    public double[] ValueAt(int frame)
    {
        if (frame <= Keys[0].Frame) return (double[])Keys[0].Value.Clone();
        if (frame >= Keys[^1].Frame) return (double[])Keys[^1].Value.Clone();
        int i = 1;
        while (Keys[i].Frame < frame) i++;
        Keyframe a = Keys[i - 1], b = Keys[i];
        if (frame == b.Frame) return (double[])b.Value.Clone();
        double u = (double)(frame - a.Frame) / (b.Frame - a.Frame);
        return Interpolation switch
        {
            Interpolation.Step => (double[])a.Value.Clone(),
            Interpolation.Smooth => Lerp(a.Value, b.Value, u * u * (3 - 2 * u)),
            Interpolation.Orbit => OrbitPath.Between(ToVector(a.Value), ToVector(b.Value), Center, u),
            _ => Lerp(a.Value, b.Value, u),
        };
    }

    private static double[] Lerp(double[] a, double[] b, double u)
    {
        double[] v = new double[a.Length];
        for (int k = 0; k < a.Length; k++) v[k] = a[k] + (b[k] - a[k]) * u;
        return v;
    }

    private static Double3 ToVector(double[] v) => v.Length == 3 ? new Double3(v[0], v[1], v[2])
        : throw new InvalidOperationException("an orbit track holds 3-vectors (the reader checks this).");
}
