using System.Collections.Generic;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>Which spacetime a scene's light moves through (Tier 2).</summary>
public enum MetricKind : byte
{
    Minkowski = 0,
    /// <summary>Schwarzschild, rendered in its Kerr–Schild chart (a = 0: horizon-penetrating, no pole).</summary>
    Schwarzschild = 1,
    /// <summary>Kerr in Cartesian Kerr–Schild coordinates (the default chart).</summary>
    Kerr = 2,
    /// <summary>
    /// Kerr in Boyer–Lindquist coordinates (for comparison), integrated in their Cartesian form
    /// (<see cref="Relativity.Metrics.CartesianBoyerLindquistKerrMetric"/>: regular on the spin axis).
    /// </summary>
    KerrBL = 3,
    /// <summary>Ellis wormhole, throat radius <see cref="MetricDesc.ThroatRadius"/>.</summary>
    Ellis = 4,
    /// <summary>The Interstellar wormhole (James et al. 2015): ρ, a, M.</summary>
    Interstellar = 5,
    /// <summary>Ten user formulas g_μν(t, x, y, z) on the Cartesian chart.</summary>
    Expression = 6,
}

/// <summary>How the thin disk's emission is coloured.</summary>
public enum DiskColoring : byte
{
    /// <summary>A blackbody at T(r) = T_in (r/r_in)^(−3/4); the observed colour is the blackbody at g·T.</summary>
    Blackbody = 0,
    /// <summary>A colour ramp over radius (inner → outer), scaled by g⁴ (bolometric I/ν⁴ invariance).</summary>
    Radius = 1,
}

/// <summary>
/// Azimuthal structure of the thin disk's emission, fixed in the disk's corotating frame (so it turns with the matter:
/// <see cref="Film.Relativistic.DiskPattern"/>).
/// </summary>
public enum DiskPatternKind : byte
{
    /// <summary>Axisymmetric emission: the disk looks the same at every time.</summary>
    None = 0,
    /// <summary>Logarithmic spiral arms: emissivity 1 + c·cos(m(ψ − cot(pitch)·ln(r/r_in))).</summary>
    Spiral = 1,
    /// <summary>Gaussian hot spots on the circle midway between the disk's edges: 1 + c·Σ exp(−d²/2w²).</summary>
    Spots = 2,
}

/// <summary>A thin equatorial accretion disk (z = 0) of a metric scene.</summary>
public sealed record AccretionDiskDesc
{
    /// <summary>Inner and outer orbital radius (Boyer–Lindquist r for Kerr) in units of the metric's length.</summary>
    public double InnerRadius { get; init; } = 6;
    public double OuterRadius { get; init; } = 20;
    public DiskColoring Coloring { get; init; } = DiskColoring.Blackbody;
    /// <summary>Emitted temperature at the inner radius, kelvin (Blackbody).</summary>
    public double Temperature { get; init; } = 8000;
    /// <summary>Inner and outer colours of the Radius ramp (linear RGB).</summary>
    public Common.Double3 InnerColor { get; init; } = new(1, 0.9, 0.6);
    public Common.Double3 OuterColor { get; init; } = new(0.6, 0.15, 0.05);
    /// <summary>Emitted radiance scale (the Blackbody colour at T_in has luminance 1 × this).</summary>
    public double Intensity { get; init; } = 1;
    /// <summary>Azimuthal emission pattern in the corotating frame (None: axisymmetric, the image of every time).</summary>
    public DiskPatternKind Pattern { get; init; } = DiskPatternKind.None;
    /// <summary>Number of arms or spots (m).</summary>
    public int PatternCount { get; init; } = 2;
    /// <summary>Spiral: the arms' relative amplitude c ∈ [0, 1]; Spots: a spot's peak emissivity above the disk's (c ≥ 0).</summary>
    public double PatternContrast { get; init; } = 0.5;
    /// <summary>Spiral: pitch angle of the logarithmic arms, degrees in (0, 90] (90: straight radial spokes).</summary>
    public double PatternPitch { get; init; } = 20;
    /// <summary>Spots: Gaussian radius w of a spot in the disk plane, in units of the metric's length.</summary>
    public double PatternWidth { get; init; } = 1.5;
    /// <summary>
    /// Observer time t_obs: the chart's coordinate time at which the camera's rays set out, in units of the metric's
    /// length (M, i.e. GM/c³). A ray that met the disk after a light travel time Δt saw it at t_emit = t_obs − Δt.
    /// </summary>
    public double Time { get; init; }
}

/// <summary>
/// Tier-2 settings: the metric a scene's light follows, the observer the camera rides with, the geodesic
/// integrator and its limits, and the astrophysical content (thin disk). Lengths are in the metric's units
/// (G = c = 1; M = 1 makes them units of M).
/// </summary>
public sealed record MetricDesc
{
    public MetricKind Kind { get; init; } = MetricKind.Kerr;
    /// <summary>M (Schwarzschild, Kerr, KerrBL).</summary>
    public double Mass { get; init; } = 1;
    /// <summary>a = J/M with |a| ≤ M (Kerr, KerrBL).</summary>
    public double Spin { get; init; }
    /// <summary>Ellis throat radius.</summary>
    public double ThroatRadius { get; init; } = 1;
    /// <summary>Interstellar wormhole ρ (throat radius), a (half length of the cylinder), M (lensing width).</summary>
    public double Rho { get; init; } = 1;
    public double HalfLength { get; init; }
    public double LensingMass { get; init; } = 0.5;
    /// <summary>Expression: g_tt, g_tx, g_ty, g_tz, g_xx, g_xy, g_xz, g_yy, g_yz, g_zz as formulas of t, x, y, z.</summary>
    public IReadOnlyList<string>? Components { get; init; }
    /// <summary>Expression: a horizon as the coordinate sphere of this radius (0: none).</summary>
    public double HorizonRadius { get; init; }

    public IntegratorKind Integrator { get; init; } = IntegratorKind.DOPRI5;
    /// <summary>
    /// Absolute and relative local-error tolerance (adaptive integrators). Not looser: at 1e-7 the Kerr shadow edges of
    /// a = 0.999 seen from r = 6.03 M move 0.06–0.09 px of a 1024² film off the prediction (the kerr-observers suite's bound
    /// is 0.02 px; 0.005 px at 1e-8).
    /// </summary>
    public double Tolerance { get; init; } = 1e-8;
    /// <summary>Affine step of fixed-step integrators (RK4); adaptive ones start from it.</summary>
    public double Step { get; init; } = 0.5;
    public int MaxSteps { get; init; } = 20_000;
    public double EscapeRadius { get; init; } = 1000;
    /// <summary>Relative horizon safety margin: rays stop at r ≤ r₊(1 + margin), capped inside the prograde photon orbit (<see cref="XPrimeRay.RendererCore.Relativity.Metrics.HorizonStop"/>).</summary>
    public double HorizonMargin { get; init; } = 1e-2;
    /// <summary>
    /// Largest step as a fraction of the current radius (caps steps far from the hole; the error controller acts below it).
    /// 0.3 (was 0.1): at 0.1 the cap, not the error controller, set most steps far from the hole; above 0.3 the controller
    /// sets them anyway (docs/RELATIVITY.md, "Step policy").
    /// </summary>
    public double MaxStepFraction { get; init; } = 0.3;
    /// <summary>Null projection every this many steps (0: never).</summary>
    public int ProjectEverySteps { get; init; } = 8;

    public ObserverKind Observer { get; init; } = ObserverKind.Static;
    /// <summary>Circular observer's orbit radius (0: the camera's own orbital radius).</summary>
    public double OrbitRadius { get; init; }
    /// <summary>Apply the frequency ratio g to disk and sky colours (false: emitted colours as they are).</summary>
    public bool Redshift { get; init; } = true;

    public AccretionDiskDesc? Disk { get; init; }

    /// <summary>
    /// Where the metric sits in the scene: a rotation and translation from the metric's own frame (centre at its origin,
    /// spin axis +z, disk in z = 0) to scene coordinates. Identity: centre at the scene origin, axis on scene +z.
    /// </summary>
    public Common.Affine3 Placement { get; init; } = Common.Affine3.Identity;

    /// <summary>
    /// The sky of a wormhole's far side, seen by rays that escape there (null: the scene's background on both sides).
    /// Scene geometry always lives on the near side.
    /// </summary>
    public BackgroundDesc? FarBackground { get; init; }
}
