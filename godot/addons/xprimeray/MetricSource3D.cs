#nullable enable
using Godot;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.Addon;

/// <summary>
/// The spacetime the scene's light follows (Tier 2): a black hole or a wormhole, the observer the film camera sees with,
/// an optional thin accretion disk and the geodesic settings. The node's origin is the metric's centre and its local +Y
/// the spin axis, so an unrotated node lays the disk in the horizontal XZ plane; it may be moved and turned, never
/// scaled. Each export is a key of the scene file's "metric" with its first letter upper-cased (names and rules in
/// <c>SceneHost.Godot.AddonNames.Metric</c>); one that does not apply to the chosen Type is warned about unless it is
/// left at its default. GrinFilmCamera reads it through the shared scene mapping. At most one per scene.
/// [Tool] only so the editor holds the node itself rather than a placeholder; it has no code that runs.
/// </summary>
[Tool]
[GlobalClass]
public partial class MetricSource3D : Node3D
{
    private static readonly MetricDesc D = new();
    private static readonly AccretionDiskDesc DD = new();

    // A metric parameter's meaning and unit are declared once, in RendererCore's metric parameter table (docs/GODOT_NODES.md
    // shows them from there); a summary here says only what is particular to the node. <value> is the unit.

    /// <summary>The spacetime: Minkowski, Schwarzschild, Kerr and KerrBL black holes, the Ellis and Interstellar wormholes, or Expression (ten formulas).</summary>
    [Export] public MetricKind Type { get; set; } = D.Kind;

    /// <value>scene length (G = c = 1)</value>
    [ExportGroup("Black hole")]
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double Mass { get; set; } = D.Mass;
    /// <summary>The spin axis is the node's local +Y.</summary>
    /// <value>scene length (G = c = 1)</value>
    [Export(PropertyHint.Range, "-1,1,0.0001,or_less,or_greater")] public double Spin { get; set; } = D.Spin;

    /// <value>scene length</value>
    [ExportGroup("Wormhole")]
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double ThroatRadius { get; set; } = D.ThroatRadius;
    /// <value>scene length</value>
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double Rho { get; set; } = D.Rho;
    /// <value>scene length</value>
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double HalfLength { get; set; } = D.HalfLength;
    /// <value>scene length (G = c = 1)</value>
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double LensingMass { get; set; } = D.LensingMass;
    /// <summary>The panorama the far side of an Ellis or Interstellar wormhole shows, read like a PanoramaSkyMaterial's (empty: the scene's background on both sides).</summary>
    [Export] public Texture2D? FarBackground { get; set; }
    /// <summary>Brightness of the far-side panorama, like PanoramaSkyMaterial.energy_multiplier.</summary>
    /// <value>factor</value>
    [Export(PropertyHint.Range, "0,16,0.01,or_greater")] public double FarBackgroundEnergy { get; set; } = 1;
    /// <summary>Orientation of the far-side panorama: Euler angles in Godot's YXZ order, like Environment.sky_rotation.</summary>
    /// <value>radians (the inspector shows degrees)</value>
    [Export(PropertyHint.Range, "-360,360,0.1,or_less,or_greater,radians_as_degrees")] public Vector3 FarBackgroundRotation { get; set; }

    /// <summary>Separated by ';'; x, y, z are the metric's axes (the node's X, −Z, Y).</summary>
    [ExportGroup("Expression")]
    [Export(PropertyHint.MultilineText)] public string Components { get; set; } = "";
    /// <value>scene length</value>
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double HorizonRadius { get; set; } = D.HorizonRadius;

    [ExportGroup("Observer")]
    [Export] public ObserverKind Observer { get; set; } = D.Observer;
    /// <value>scene length</value>
    [Export(PropertyHint.Range, "0,1000,0.001,or_greater")] public double OrbitRadius { get; set; } = D.OrbitRadius;
    [Export] public bool Redshift { get; set; } = D.Redshift;

    /// <summary>Adds the thin accretion disk in the plane through the node's origin perpendicular to its +Y; the Disk… properties apply only while it is on.</summary>
    [ExportGroup("Accretion disk")]
    [Export] public bool Disk { get; set; }
    /// <value>scene length (orbital radius)</value>
    [Export(PropertyHint.Range, "0,1000,0.001,or_greater")] public double DiskInnerRadius { get; set; } = DD.InnerRadius;
    /// <value>scene length (orbital radius)</value>
    [Export(PropertyHint.Range, "0.001,1000,0.001,or_greater")] public double DiskOuterRadius { get; set; } = DD.OuterRadius;
    [Export] public DiskColoring DiskColoring { get; set; } = DD.Coloring;
    /// <value>kelvin</value>
    [Export(PropertyHint.Range, "100,100000,1,or_greater")] public double DiskTemperature { get; set; } = DD.Temperature;
    /// <summary>Linear RGB like the scene file, not sRGB like a material's albedo.</summary>
    [Export(PropertyHint.ColorNoAlpha)] public Color DiskInnerColor { get; set; } = ToColor(DD.InnerColor);
    /// <summary>Linear RGB.</summary>
    [Export(PropertyHint.ColorNoAlpha)] public Color DiskOuterColor { get; set; } = ToColor(DD.OuterColor);
    /// <value>factor</value>
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double DiskIntensity { get; set; } = DD.Intensity;
    /// <summary>Spiral arms or hot spots that turn with the disk's matter; DiskTime is the observer time in M.</summary>
    [Export] public DiskPatternKind DiskPattern { get; set; } = DD.Pattern;
    /// <value>arms or spots</value>
    [Export(PropertyHint.Range, "1,64,1,or_greater")] public int DiskPatternCount { get; set; } = DD.PatternCount;
    /// <value>—</value>
    [Export(PropertyHint.Range, "0,10,0.001,or_greater")] public double DiskPatternContrast { get; set; } = DD.PatternContrast;
    /// <value>degrees</value>
    [Export(PropertyHint.Range, "0.1,90,0.1")] public double DiskPatternPitch { get; set; } = DD.PatternPitch;
    /// <value>metric length units (M)</value>
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double DiskPatternWidth { get; set; } = DD.PatternWidth;
    /// <value>metric time units (M)</value>
    [Export(PropertyHint.Range, "-100000,100000,0.001,or_greater,or_less")] public double DiskTime { get; set; } = DD.Time;

    [ExportGroup("Geodesics")]
    [Export] public IntegratorKind Integrator { get; set; } = D.Integrator;
    // The hint's step is small enough for tolerances down to 1e-14 (Godot would round to its default 0.001 step).
    /// <value>dimensionless</value>
    [Export(PropertyHint.Range, "1e-14,0.01,1e-14,or_greater,exp")] public double Tolerance { get; set; } = D.Tolerance;
    /// <value>affine parameter</value>
    [Export(PropertyHint.Range, "1e-6,10,1e-6,or_greater")] public double Step { get; set; } = D.Step;
    /// <value>steps</value>
    [Export(PropertyHint.Range, "1,1000000,1,or_greater")] public int MaxSteps { get; set; } = D.MaxSteps;
    /// <value>scene length (from the node's origin)</value>
    [Export(PropertyHint.Range, "0.001,100000,0.001,or_greater")] public double EscapeRadius { get; set; } = D.EscapeRadius;
    /// <value>fraction of the horizon radius</value>
    [Export(PropertyHint.Range, "0,1,1e-6,or_greater")] public double HorizonMargin { get; set; } = D.HorizonMargin;
    /// <value>fraction of the radius</value>
    [Export(PropertyHint.Range, "1e-6,1,1e-6,or_greater")] public double MaxStepFraction { get; set; } = D.MaxStepFraction;
    /// <value>steps</value>
    [Export(PropertyHint.Range, "0,1000,1,or_greater")] public int ProjectEvery { get; set; } = D.ProjectEverySteps;

    private static Color ToColor(RendererCore.Common.Double3 c) => new((float)c.X, (float)c.Y, (float)c.Z);
}
