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

    [Export] public MetricKind Type { get; set; } = D.Kind;

    /// <summary>M (Schwarzschild, Kerr, KerrBL); with mass 1 every length is in units of M.</summary>
    [ExportGroup("Black hole")]
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double Mass { get; set; } = D.Mass;
    /// <summary>a = J/M about the node's +Y (Kerr, KerrBL); |Spin| ≤ Mass.</summary>
    [Export(PropertyHint.Range, "-1,1,0.0001,or_less,or_greater")] public double Spin { get; set; } = D.Spin;

    /// <summary>Ellis throat radius.</summary>
    [ExportGroup("Wormhole")]
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double ThroatRadius { get; set; } = D.ThroatRadius;
    /// <summary>Interstellar ρ, a and M.</summary>
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double Rho { get; set; } = D.Rho;
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double HalfLength { get; set; } = D.HalfLength;
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double LensingMass { get; set; } = D.LensingMass;
    /// <summary>The panorama the far side shows (empty: the scene's background on both sides).</summary>
    [Export] public Texture2D? FarBackground { get; set; }
    [Export(PropertyHint.Range, "0,16,0.01,or_greater")] public double FarBackgroundEnergy { get; set; } = 1;
    /// <summary>Like Environment.sky_rotation: radians, shown in degrees.</summary>
    [Export(PropertyHint.Range, "-360,360,0.1,or_less,or_greater,radians_as_degrees")] public Vector3 FarBackgroundRotation { get; set; }

    /// <summary>Ten formulas g_tt; g_tx; g_ty; g_tz; g_xx; g_xy; g_xz; g_yy; g_yz; g_zz of t, x, y, z, separated by ';'.</summary>
    [ExportGroup("Expression")]
    [Export(PropertyHint.MultilineText)] public string Components { get; set; } = "";
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double HorizonRadius { get; set; } = D.HorizonRadius;

    [ExportGroup("Observer")]
    [Export] public ObserverKind Observer { get; set; } = D.Observer;
    /// <summary>Circular observer's orbit radius (0: the camera's own).</summary>
    [Export(PropertyHint.Range, "0,1000,0.001,or_greater")] public double OrbitRadius { get; set; } = D.OrbitRadius;
    /// <summary>Shift disk and sky colours by the frequency ratio g.</summary>
    [Export] public bool Redshift { get; set; } = D.Redshift;

    [ExportGroup("Accretion disk")]
    [Export] public bool Disk { get; set; }
    [Export(PropertyHint.Range, "0,1000,0.001,or_greater")] public double DiskInnerRadius { get; set; } = DD.InnerRadius;
    [Export(PropertyHint.Range, "0.001,1000,0.001,or_greater")] public double DiskOuterRadius { get; set; } = DD.OuterRadius;
    [Export] public DiskColoring DiskColoring { get; set; } = DD.Coloring;
    /// <summary>Kelvin at the inner edge (Blackbody).</summary>
    [Export(PropertyHint.Range, "100,100000,1,or_greater")] public double DiskTemperature { get; set; } = DD.Temperature;
    /// <summary>Radius ramp colours, linear RGB like the scene file (not sRGB like a material's albedo).</summary>
    [Export(PropertyHint.ColorNoAlpha)] public Color DiskInnerColor { get; set; } = ToColor(DD.InnerColor);
    [Export(PropertyHint.ColorNoAlpha)] public Color DiskOuterColor { get; set; } = ToColor(DD.OuterColor);
    [Export(PropertyHint.Range, "0,100,0.001,or_greater")] public double DiskIntensity { get; set; } = DD.Intensity;
    /// <summary>Spiral arms or hot spots that turn with the disk's matter; DiskTime is the observer time in M.</summary>
    [Export] public DiskPatternKind DiskPattern { get; set; } = DD.Pattern;
    [Export(PropertyHint.Range, "1,64,1,or_greater")] public int DiskPatternCount { get; set; } = DD.PatternCount;
    [Export(PropertyHint.Range, "0,10,0.001,or_greater")] public double DiskPatternContrast { get; set; } = DD.PatternContrast;
    [Export(PropertyHint.Range, "0.1,90,0.1")] public double DiskPatternPitch { get; set; } = DD.PatternPitch;
    [Export(PropertyHint.Range, "0.001,100,0.001,or_greater")] public double DiskPatternWidth { get; set; } = DD.PatternWidth;
    [Export(PropertyHint.Range, "-100000,100000,0.001,or_greater,or_less")] public double DiskTime { get; set; } = DD.Time;

    [ExportGroup("Geodesics")]
    [Export] public IntegratorKind Integrator { get; set; } = D.Integrator;
    /// <summary>Steps small enough for tolerances down to 1e-14 (Godot would round to its default 0.001 step).</summary>
    [Export(PropertyHint.Range, "1e-14,0.01,1e-14,or_greater,exp")] public double Tolerance { get; set; } = D.Tolerance;
    [Export(PropertyHint.Range, "1e-6,10,1e-6,or_greater")] public double Step { get; set; } = D.Step;
    [Export(PropertyHint.Range, "1,1000000,1,or_greater")] public int MaxSteps { get; set; } = D.MaxSteps;
    [Export(PropertyHint.Range, "0.001,100000,0.001,or_greater")] public double EscapeRadius { get; set; } = D.EscapeRadius;
    [Export(PropertyHint.Range, "0,1,1e-6,or_greater")] public double HorizonMargin { get; set; } = D.HorizonMargin;
    [Export(PropertyHint.Range, "1e-6,1,1e-6,or_greater")] public double MaxStepFraction { get; set; } = D.MaxStepFraction;
    [Export(PropertyHint.Range, "0,1000,1,or_greater")] public int ProjectEvery { get; set; } = D.ProjectEverySteps;

    private static Color ToColor(RendererCore.Common.Double3 c) => new((float)c.X, (float)c.Y, (float)c.Z);
}
