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
    /// <summary>GRIN adds δn to the index; GordonMetric adds −δn (the gradient negated).</summary>
    [Export] public MetricModel Model { get; set; } = D.Model;
    /// <summary>Support and profile coordinate ρ: SphereRadial a ball (ρ = |q|), BoxVolume a box (ρ = max |q_i|), in the node's local frame q.</summary>
    [Export] public FieldShapeType Shape { get; set; } = D.Shape;
    /// <summary>Profile law, including the Luneburg, Maxwell fish-eye and Eaton lenses and Expression.</summary>
    [Export] public FieldCurveType Curve { get; set; } = D.Curve;
    /// <summary>Curve coefficient a (Linear: δn = Amplitude·(a + b·u)).</summary>
    /// <value>—</value>
    [ExportGroup("Curve coefficients")]
    [Export] public double A { get; set; } = D.A;
    /// <summary>Curve coefficient b.</summary>
    /// <value>—</value>
    [Export] public double B { get; set; } = D.B;
    /// <summary>Curve coefficient c.</summary>
    /// <value>—</value>
    [Export] public double C { get; set; } = D.C;
    /// <summary>Where u = 0 (the profile starts); must be smaller than ROuter.</summary>
    /// <value>node-local length (the node's scale stretches it)</value>
    [ExportGroup("Extent")]
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double RInner { get; set; } = D.RInner;
    /// <summary>Where u = 1, and the extent of the support (ρ ≤ ROuter).</summary>
    /// <value>node-local length</value>
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double ROuter { get; set; } = D.ROuter;
    /// <summary>Scale of δn for the curve laws; n₀ of the Maxwell fish-eye.</summary>
    /// <value>refractive index (dimensionless)</value>
    [Export] public double Amplitude { get; set; } = D.Amplitude;
    /// <summary>Lens-profile radius R; 0 uses ROuter.</summary>
    /// <value>node-local length</value>
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double ProfileRadius { get; set; } = D.ProfileRadius;
    /// <summary>Formula for n over local x, y, z, r when Curve is Expression.</summary>
    [ExportGroup("Expression")]
    [Export(PropertyHint.MultilineText)] public string Expression { get; set; } = "";
    /// <summary>BoxVolume only: profile over local y (a gradient slab).</summary>
    [Export] public bool SlabY { get; set; }
}
