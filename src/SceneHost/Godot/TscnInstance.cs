namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// How the .tscn reader represents <c>[node name="Ship" parent="." instance=ExtResource("3")]</c>: a node of type
/// <see cref="Kind"/> whose <see cref="Property"/> is the instanced PackedScene resource (its path and file on disk).
/// The node carries its own transform, like any Node3D: Godot's instanced scenes here are 3D roots.
/// </summary>
public static class TscnInstance
{
    public const string Kind = "InstancedScene";
    public const string Property = "instance";
}
