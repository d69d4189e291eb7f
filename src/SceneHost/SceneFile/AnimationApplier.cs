using System.Collections.Generic;
using System.Linq;
using XPrimeRay.SceneHost.Animation;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Turns an animated scene's JSON into the still scene of one frame: the <c>"animation"</c> member is removed and each
/// track's target gets the track's value at the frame, in place of the file's value (or added, with any missing
/// objects on its way, when the file leaves it at its default; such a key is placed at the track's target). The new
/// values are nodes placed at the key they come from (the key at or before the frame), so the scene readers' checks of
/// the frame's values — a field of view out of range, lookAt at the position — point at that keyframe, with its line
/// and column.
/// </summary>
internal static class AnimationApplier
{
    public static void Apply(JsonNode root, ReadAnimation animation, int frame, SceneDiagnostics d)
    {
        root.Members.RemoveAll(m => m.Key == "animation");
        foreach (ReadTrack t in animation.Tracks)
        {
            int k = 0;
            while (k + 1 < t.Track.Keys.Count && t.Track.Keys[k + 1].Frame <= frame) k++;
            JsonNode at = t.ValueNodes[k];
            if (Parent(root, t, d) is not { } place) continue;
            (JsonNode parent, string key) = place;
            var value = Node(t.Track.ValueAt(frame), at);
            int i = parent.Members.FindIndex(m => m.Key == key);
            // A key the file leaves out is placed at the track's target, so an unknown key is reported there once;
            // its value stays at the keyframe, where a value the scene cannot take is reported.
            var member = i >= 0 ? parent.Members[i] with { Value = value } : new JsonMember(key, t.TargetNode.Line, t.TargetNode.Column, t.TargetNode.Path, value);
            if (i >= 0) parent.Members[i] = member; else parent.Members.Add(member);
        }
    }

    /// <summary>The object holding the target's last key (creating missing objects), or null after an error.</summary>
    private static (JsonNode Parent, string Key)? Parent(JsonNode root, ReadTrack t, SceneDiagnostics d)
    {
        IReadOnlyList<TargetStep> steps = TargetPath.Parse(t.Track.Target)!;
        JsonNode node = root;
        string walked = "";
        for (int s = 0; s < steps.Count; s++)
        {
            TargetStep step = steps[s];
            walked += (walked.Length > 0 ? "." : "") + step.Key;
            if (node.Kind != JsonKind.Object)
            {
                d.Error(t.TargetNode, $"target '{t.Track.Target}': the scene's value before '{step.Key}' is {node.Describe()}, not an object", TargetPath.Fix);
                return null;
            }
            if (s == steps.Count - 1) return (node, step.Key);
            JsonMember? m = node.Find(step.Key);
            if (m is null)
            {
                if (step.Selector is not null)
                {
                    d.Error(t.TargetNode, $"target '{t.Track.Target}': the scene has no '{walked}' array", $"check the target against the scene, or add '{walked}' to it");
                    return null;
                }
                m = new JsonMember(step.Key, t.TargetNode.Line, t.TargetNode.Column, t.TargetNode.Path, new JsonNode(JsonKind.Object, t.TargetNode.Line, t.TargetNode.Column, t.TargetNode.Path));
                node.Members.Add(m);
            }
            node = m.Value;
            if (step.Selector is { } selector)
            {
                walked += $"[{selector}]";
                if (Element(node, selector) is not { } element)
                {
                    string names = string.Join(", ", node.Items.Select(NameOf).OfType<string>());
                    d.Error(t.TargetNode, $"target '{t.Track.Target}': '{step.Key}' has no element {(int.TryParse(selector, out _) ? "at index" : "named")} {selector}",
                        node.Kind == JsonKind.Array ? $"'{step.Key}' holds {node.Items.Count} elements{(names.Length > 0 ? $", named {names}" : "")}" : $"'{step.Key}' is {node.Describe()}, not an array");
                    return null;
                }
                node = element;
            }
        }
        return null;
    }

    private static JsonNode? Element(JsonNode array, string selector)
    {
        if (array.Kind != JsonKind.Array) return null;
        if (int.TryParse(selector, System.Globalization.NumberStyles.None, System.Globalization.CultureInfo.InvariantCulture, out int index))
            return index < array.Items.Count ? array.Items[index] : null;
        return array.Items.FirstOrDefault(i => NameOf(i) == selector);
    }

    private static string? NameOf(JsonNode item) => item.Kind == JsonKind.Object && item.Find("name")?.Value is { Kind: JsonKind.String } n ? n.Text : null;

    /// <summary>A number (one component) or an array of numbers, placed at <paramref name="at"/>.</summary>
    private static JsonNode Node(double[] v, JsonNode at)
    {
        static JsonNode Number(double x, JsonNode place) => new(JsonKind.Number, place.Line, place.Column, place.Path) { Number = x, Text = AnimationReader.Text(x) };
        if (at.Kind == JsonKind.Number) return Number(v[0], at);
        var array = new JsonNode(JsonKind.Array, at.Line, at.Column, at.Path);
        for (int i = 0; i < v.Length; i++) array.Items.Add(Number(v[i], at.Items[i]));
        return array;
    }
}
