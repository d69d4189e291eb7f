#nullable enable
using Godot;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.Addon;

/// <summary>
/// Asks for the cached n/∇n grid (core <c>XPrimeRay.RendererCore.Fields.CachedFieldGrid</c>) over the fields'
/// region: Pass-1 then reads trilinear samples instead of evaluating every field. One per scene.
/// </summary>
[GlobalClass]
public partial class FieldGrid3D : Node
{
    private static readonly RenderSettingsDesc D = new();

    /// <summary>Samples along each axis of the fields' bounding box (the scene file's <c>fieldGrid.resolution</c>); below 2 is warned about and the default used.</summary>
    /// <value>samples per axis</value>
    [Export(PropertyHint.Range, "2,512,1")] public int Resolution { get; set; } = D.FieldGridResolution;
}
