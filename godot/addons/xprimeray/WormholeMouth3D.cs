#nullable enable
using Godot;

namespace XPrimeRay.Addon;

/// <summary>
/// A wormhole mouth whose far side is another scene: the node is mouth A (its origin the mouth's centre; rotate it freely,
/// scale it uniformly), FarScene is the far universe (a .tscn whose objects, light and sky form a world of its own, read from
/// its file) and FarTransform places mouth B in it. The profile is the compact flare (exactly flat beyond Rho + FlareWidth/2,
/// times the scale): light is straight everywhere but inside the two mouths. A ray entering A at direction u from its centre
/// leaves B at u in B's frame. Each export is a key of the scene file's atlas wormhole with its first letter upper-cased
/// (<c>SceneHost.Godot.GodotWormholeMapping</c>). [Tool] only so the editor holds the node itself; no code runs.
/// </summary>
[Tool]
[GlobalClass]
public partial class WormholeMouth3D : Node3D
{
    /// <summary>The far universe: a .tscn scene (not instanced here; its file is read when the film renders).</summary>
    [Export] public PackedScene? FarScene { get; set; }
    /// <summary>Mouth B in the far scene's coordinates (rotation, translation, uniform scale).</summary>
    [Export] public Transform3D FarTransform { get; set; } = Transform3D.Identity;

    /// <summary>Throat radius ρ.</summary>
    /// <value>node-local length (times the node's uniform scale)</value>
    [ExportGroup("Profile")]
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double Rho { get; set; } = 1;
    /// <summary>Half the length of the cylindrical throat (0: none).</summary>
    /// <value>node-local length</value>
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double HalfLength { get; set; }
    /// <summary>Proper length over which the mouth opens to flat space: beyond Rho + FlareWidth/2 light flies straight.</summary>
    /// <value>node-local length</value>
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double FlareWidth { get; set; } = 1;
    /// <summary>Most throats one ray may pass (the smallest over the scene's mouths is used).</summary>
    /// <value>crossings</value>
    [Export(PropertyHint.Range, "0,1024,1")] public int CrossingBudget { get; set; } = 16;
}
