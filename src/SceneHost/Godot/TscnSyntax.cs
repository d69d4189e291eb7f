using System.Collections.Generic;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>A reference written as <c>SubResource("id")</c> or <c>ExtResource("id")</c>, resolved after parsing.</summary>
internal sealed record TscnReference(bool External, string Id, int Line, int Column);

/// <summary>One <c>key = value</c> line under a section.</summary>
internal sealed record TscnProperty(string Key, object? Value, int Line, int Column);

/// <summary>
/// One bracketed section of a Godot text scene or resource — <c>[node name="Lens" type="Node3D" parent="."]</c> —
/// with the properties written under it.
/// </summary>
internal sealed class TscnSection(string tag, int line, int column)
{
    public string Tag { get; } = tag;
    public int Line { get; } = line;
    public int Column { get; } = column;
    public Dictionary<string, object?> Attributes { get; } = new(System.StringComparer.Ordinal);
    public List<TscnProperty> Properties { get; } = new();

    /// <summary>How messages name the section, e.g. <c>[node name="Lens"]</c>.</summary>
    public string Label => Attributes.TryGetValue("name", out object? n) && n is string s ? $"[{Tag} name=\"{s}\"]"
        : Attributes.TryGetValue("id", out object? id) && id is not null ? $"[{Tag} id=\"{id}\"]" : $"[{Tag}]";
}
