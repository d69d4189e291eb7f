#nullable enable
using Godot;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.Addon;

/// <summary>
/// An authored refractive-index field (charter §7.1): the node's transform places, rotates and scales the
/// field's local frame. Exports mirror <see cref="FieldSourceDesc"/> one to one (names in
/// <c>SceneHost.Godot.AddonNames.Field</c>); GrinFilmCamera reads them through the shared scene mapping.
/// </summary>
[GlobalClass]
public partial class FieldSource3D : Node3D
{
    private static readonly FieldSourceDesc D = new();

    /// <summary>Off keeps the field in the snapshot but contributing nothing.</summary>
    [Export] public bool Enabled { get; set; } = true;
    [Export] public MetricModel Model { get; set; } = D.Model;
    [Export] public FieldShapeType Shape { get; set; } = D.Shape;
    /// <summary>Profile law, including the Luneburg, Maxwell fish-eye and Eaton lenses and Expression.</summary>
    [Export] public FieldCurveType Curve { get; set; } = D.Curve;
    [ExportGroup("Curve coefficients")]
    [Export] public double A { get; set; } = D.A;
    [Export] public double B { get; set; } = D.B;
    [Export] public double C { get; set; } = D.C;
    [ExportGroup("Extent")]
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double RInner { get; set; } = D.RInner;
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double ROuter { get; set; } = D.ROuter;
    [Export] public double Amplitude { get; set; } = D.Amplitude;
    /// <summary>Lens-profile radius R; 0 uses ROuter.</summary>
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double ProfileRadius { get; set; } = D.ProfileRadius;
    /// <summary>Formula for n over local x, y, z, r when Curve is Expression.</summary>
    [ExportGroup("Expression")]
    [Export(PropertyHint.MultilineText)] public string Expression { get; set; } = "";
    /// <summary>BoxVolume only: profile over local y (a gradient slab).</summary>
    [Export] public bool SlabY { get; set; }
}
