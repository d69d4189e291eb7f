#nullable enable
using Godot;

namespace XPrimeRay.Addon;

/// <summary>
/// Asks for the cached n/∇n grid (core <c>XPrimeRay.RendererCore.Fields.FieldGrid3D</c>) over the fields'
/// region: Pass-1 then reads trilinear samples instead of evaluating every field. One per scene.
/// </summary>
[GlobalClass]
public partial class FieldGrid3D : Node
{
    /// <summary>Samples along each axis of the fields' bounding box.</summary>
    [Export(PropertyHint.Range, "2,512,1")] public int Resolution { get; set; } = new XPrimeRay.RendererCore.Scene.RenderSettingsDesc().FieldGridResolution;
}
