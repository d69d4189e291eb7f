using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Animation;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>A track as read, with the nodes its errors point at: its target and each key's value.</summary>
internal sealed record ReadTrack(AnimationTrack Track, JsonNode TargetNode, IReadOnlyList<JsonNode> ValueNodes);

/// <summary>An <c>"animation"</c> section as read.</summary>
internal sealed record ReadAnimation(AnimationDesc Desc, IReadOnlyList<ReadTrack> Tracks);

/// <summary>
/// Reads the root's <c>"animation"</c> (docs/SCENE_FORMAT.md, "Animation") and checks everything about it that does
/// not depend on a frame: the frame range, each track's target syntax, interpolation and keys (whole, increasing
/// frames; numbers or number arrays of one length; orbit keys that can be joined). Where a target points into the
/// scene is checked when a frame is applied (<see cref="AnimationApplier"/>).
/// </summary>
internal static class AnimationReader
{
    private static readonly Interpolation[] Interpolations = [Interpolation.Linear, Interpolation.Smooth, Interpolation.Step, Interpolation.Orbit];

    public static ReadAnimation? Read(JsonNode root, SceneDiagnostics d)
    {
        if (root.Find("animation") is not { } member) return null;
        var a = ObjectReader.Open(member.Value, "animation", "the animation", d);
        if (a is null) return null;
        (int first, int last) = Frames(a) ?? (0, 0);
        double fps = a.Number("fps", NumberRule.Positive) ?? 24;
        IReadOnlyList<JsonNode>? trackNodes = a.Array("tracks", "[ { \"target\": \"camera.fovY\", \"keys\": [ … ] } ]");
        if (trackNodes is null && !a.Has("tracks"))
            d.Error(a.Node, "the animation has no 'tracks'", "add \"tracks\": [ { \"target\": \"camera.position\", \"keys\": [ { \"frame\": 1, \"value\": [0, 1, 5] } ] } ]");
        var tracks = new List<ReadTrack>();
        var targets = new Dictionary<string, JsonNode>(StringComparer.Ordinal);
        foreach (JsonNode node in trackNodes ?? [])
        {
            if (Track(ObjectReader.Open(node, "track", "an animation track", d)) is not { } t) continue;
            if (targets.TryGetValue(t.Track.Target, out JsonNode? earlier))
                d.Error(t.TargetNode, $"two tracks animate '{t.Track.Target}' (the first at line {earlier.Line})", "merge their keys into one track");
            else targets[t.Track.Target] = t.TargetNode;
            tracks.Add(t);
        }
        return new ReadAnimation(new AnimationDesc(first, last, fps, tracks.Select(t => t.Track).ToList()), tracks);
    }

    private static (int, int)? Frames(ObjectReader a)
    {
        const string Example = "write \"frames\": [1, 96] (the first and last frame, both included)";
        if (a.Get("frames") is not { } n)
        {
            a.Diagnostics.Error(a.Node, "the animation has no 'frames'", Example);
            return null;
        }
        if (n.Kind != JsonKind.Array || n.Items.Count != 2)
            return JsonValueReader.TypeError<(int, int)>(n, a.Diagnostics, "an array [first, last]", Example);
        int? first = JsonValueReader.Integer(n.Items[0], a.Diagnostics, "the first frame", 0, 9_999_999);
        int? last = JsonValueReader.Integer(n.Items[1], a.Diagnostics, "the last frame", 0, 9_999_999);
        if (first is not { } f || last is not { } l) return null;
        if (l < f)
        {
            a.Diagnostics.Error(n, $"the last frame ({l}) comes before the first ({f})", "write [first, last] with first ≤ last");
            return null;
        }
        return (f, l);
    }

    private static ReadTrack? Track(ObjectReader? t)
    {
        if (t is null) return null;
        SceneDiagnostics d = t.Diagnostics;
        string? target = t.String("target");
        if (target is null && !t.Has("target"))
            d.Error(t.Node, "the track has no 'target'", "add \"target\": \"camera.position\" (the scene key it animates)");
        else if (target is not null && TargetPath.Problem(target) is { } bad)
        {
            t.Error("target", $"target '{target}' {bad}", TargetPath.Fix);
            target = null;
        }
        Interpolation interpolation = t.Has("interpolation") ? t.Enum("interpolation", "interpolation", Interpolations) ?? Interpolation.Linear : Interpolation.Linear;
        Double3 center = Double3.Zero;
        if (t.Has("center"))
        {
            if (interpolation != Interpolation.Orbit) t.ErrorAtKey("center", "'center' applies only to \"interpolation\": \"orbit\"", "remove 'center' or use the orbit interpolation");
            else center = t.Vec3("center", example: "[0, 0, 0]") ?? center;
        }
        IReadOnlyList<JsonNode>? keyNodes = t.Array("keys", "[ { \"frame\": 1, \"value\": 60 } ]");
        if (keyNodes is null && !t.Has("keys"))
            d.Error(t.Node, "the track has no 'keys'", "add \"keys\": [ { \"frame\": 1, \"value\": … }, … ]");
        else if (keyNodes is { Count: 0 })
            t.Error("keys", "the track has no keys", "give at least one { \"frame\": N, \"value\": … }");
        var keys = new List<Keyframe>();
        var valueNodes = new List<JsonNode>();
        // After a bad key the checks between keys (increasing frames, one shape, orbit steps) would only echo it.
        bool ok = true;
        foreach (JsonNode kn in keyNodes ?? [])
        {
            var k = ObjectReader.Open(kn, "keyframe", "a keyframe", d);
            if (k is null) { ok = false; continue; }
            int? frame = k.Integer("frame", 0, 9_999_999);
            if (frame is null && !k.Has("frame")) d.Error(k.Node, "the keyframe has no 'frame'", "add \"frame\": N (a whole frame number)");
            JsonNode? valueNode = k.Get("value");
            double[]? value = valueNode is null ? null : Value(valueNode, d);
            if (valueNode is null) d.Error(k.Node, "the keyframe has no 'value'", "add \"value\": a number or an array of numbers, like the key it animates");
            if (frame is not { } f || value is null || !ok) { ok = false; continue; }
            if (keys.Count > 0 && f <= keys[^1].Frame)
            {
                k.Error("frame", $"keyframe frames must increase along the track, but frame {f} follows frame {keys[^1].Frame}", "list the keys in increasing frame order, each frame once");
                ok = false;
                continue;
            }
            if (keys.Count > 0 && value.Length != keys[0].Value.Length)
            {
                d.Error(valueNode!, $"this key's value has {Shape(value.Length)} but the track's first key has {Shape(keys[0].Value.Length)}", "give every key of a track a value of the same shape");
                ok = false;
                continue;
            }
            if (interpolation == Interpolation.Orbit)
            {
                if (value.Length != 3)
                {
                    d.Error(valueNode!, $"an orbit track's values are positions [x, y, z] but this is {Shape(value.Length)}", "use [x, y, z], or another interpolation for this key");
                    ok = false;
                    continue;
                }
                string? problem = keys.Count == 0 ? OrbitPath.Problem(Vector(value), Vector(value), center) : OrbitPath.Problem(Vector(keys[^1].Value), Vector(value), center);
                if (problem is not null)
                {
                    d.Error(valueNode!, problem, "move the key off the centre and the polar axis, and add a key in between so consecutive keys are less than 180° apart");
                    ok = false;
                    continue;
                }
            }
            keys.Add(new Keyframe(f, value));
            valueNodes.Add(valueNode!);
        }
        if (!ok || target is null || keys.Count == 0) return null;
        return new ReadTrack(new AnimationTrack(target!, interpolation, keys, center), t.Get("target")!, valueNodes);
    }

    private static Double3 Vector(double[] v) => new(v[0], v[1], v[2]);

    private static string Shape(int n) => n == 1 ? "one number" : $"{n} numbers";

    /// <summary>A number, or an array of numbers (each finite), as components.</summary>
    private static double[]? Value(JsonNode n, SceneDiagnostics d)
    {
        if (n.Kind == JsonKind.Number) return JsonValueReader.Number(n, d, "a keyframe value") is { } x ? [x] : null;
        if (n.Kind != JsonKind.Array || n.Items.Count == 0 || n.Items.Any(i => i.Kind != JsonKind.Number))
            return JsonValueReader.TypeErrorRef<double[]>(n, d, "a number or an array of numbers", "animate numeric keys only, e.g. \"value\": [0, 1, 5] or \"value\": 45");
        double[] v = new double[n.Items.Count];
        for (int i = 0; i < v.Length; i++)
            if (JsonValueReader.Number(n.Items[i], d, "a keyframe value") is { } x) v[i] = x;
            else return null;
        return v;
    }

    /// <summary>The JSON text of a component, round-trip exact (what a still scene with this value would hold).</summary>
    internal static string Text(double v) => v.ToString("R", CultureInfo.InvariantCulture);
}
