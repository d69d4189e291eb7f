using System;
using System.Collections.Generic;
using System.Globalization;

namespace XPrimeRay.RendererCore.Scene.MetricParameters;

/// <summary>
/// The thin equatorial accretion disk: the optional "disk" object. Its radii matter for a traced ray (where it is
/// hit); its colouring only for a rendered image.
/// </summary>
public static class DiskParameters
{
    public static readonly MetricParameterGroup Group = new("disk", "accretionDisk", "the accretion disk",
        "A thin equatorial accretion disk (z = 0) of Keplerian emitters.", m => m.Disk is not null, m => m with { Disk = Of(m) });

    public static readonly MetricParameter InnerRadius = MetricParameter.Number("innerRadius", NumberRange.NonNegative,
        "Inner edge in orbital radius (Boyer–Lindquist r for Kerr).",
        m => Of(m).InnerRadius, (m, v) => m with { Disk = Of(m) with { InnerRadius = v } })
        with { Group = Group, TraceOptionName = "--disk", OptionValueName = "INNER" };

    public static readonly MetricParameter OuterRadius = MetricParameter.Number("outerRadius", NumberRange.Positive,
        "Outer edge in orbital radius; must exceed innerRadius.",
        m => Of(m).OuterRadius, (m, v) => m with { Disk = Of(m) with { OuterRadius = v } })
        with { Group = Group, TraceOptionName = "--disk", OptionValueName = "OUTER" };

    public static readonly MetricParameter Coloring = MetricParameter.Choice("coloring", "disk coloring",
        [DiskColoring.Blackbody, DiskColoring.Radius],
        "Blackbody (temperature at the inner edge, falling as r^(−3/4); observed as the blackbody at g·T) or Radius "
        + "(a ramp from innerColor to outerColor, scaled by g⁴).",
        m => Of(m).Coloring, (m, v) => m with { Disk = Of(m) with { Coloring = v } }) with { Group = Group, PerRay = false };

    public static readonly MetricParameter Temperature = MetricParameter.Number("temperature", NumberRange.Positive,
        "Emitted temperature at innerRadius, kelvin.",
        m => Of(m).Temperature, (m, v) => m with { Disk = Of(m) with { Temperature = v } })
        with { Group = Group, PerRay = false, Condition = new MetricCondition(Coloring, "Blackbody") };

    public static readonly MetricParameter InnerColor = MetricParameter.Color("innerColor", "Radius ramp colour at innerRadius (linear RGB).",
        m => Of(m).InnerColor, (m, v) => m with { Disk = Of(m) with { InnerColor = v } })
        with { Group = Group, PerRay = false, Condition = new MetricCondition(Coloring, "Radius") };

    public static readonly MetricParameter OuterColor = MetricParameter.Color("outerColor", "Radius ramp colour at outerRadius (linear RGB).",
        m => Of(m).OuterColor, (m, v) => m with { Disk = Of(m) with { OuterColor = v } })
        with { Group = Group, PerRay = false, Condition = new MetricCondition(Coloring, "Radius") };

    public static readonly MetricParameter Intensity = MetricParameter.Number("intensity", NumberRange.NonNegative,
        "Emitted radiance scale (the Blackbody colour at the inner edge has luminance 1 × this).",
        m => Of(m).Intensity, (m, v) => m with { Disk = Of(m) with { Intensity = v } }) with { Group = Group, PerRay = false };

    public static readonly MetricParameter Pattern = MetricParameter.Choice("pattern", "disk pattern",
        [DiskPatternKind.None, DiskPatternKind.Spiral, DiskPatternKind.Spots],
        "Azimuthal emission pattern fixed in the corotating frame, so it turns with the Keplerian matter over time: None "
        + "(axisymmetric), Spiral (logarithmic arms) or Spots (hot spots midway between the edges); docs/RELATIVITY.md, Disk patterns.",
        m => Of(m).Pattern, (m, v) => m with { Disk = Of(m) with { Pattern = v } }) with { Group = Group, PerRay = false };

    public static readonly MetricParameter PatternCount = MetricParameter.WholeNumber("patternCount", 1,
        "Number of spiral arms or hot spots.",
        m => Of(m).PatternCount, (m, v) => m with { Disk = Of(m) with { PatternCount = v } })
        with { Group = Group, PerRay = false, Condition = new MetricCondition(Pattern, "Spiral", "Spots") };

    public static readonly MetricParameter PatternContrast = MetricParameter.Number("patternContrast", NumberRange.NonNegative,
        "Spiral: relative amplitude of the arms, at most 1 (emissivity 1 ± contrast); Spots: a spot centre's emissivity above the disk's (1 + contrast).",
        m => Of(m).PatternContrast, (m, v) => m with { Disk = Of(m) with { PatternContrast = v } })
        with { Group = Group, PerRay = false, Condition = new MetricCondition(Pattern, "Spiral", "Spots") };

    public static readonly MetricParameter PatternPitch = MetricParameter.Number("patternPitch", NumberRange.Positive,
        "Pitch angle of the logarithmic arms, degrees, at most 90 (90: straight radial spokes; small: tightly wound).",
        m => Of(m).PatternPitch, (m, v) => m with { Disk = Of(m) with { PatternPitch = v } })
        with { Group = Group, PerRay = false, Condition = new MetricCondition(Pattern, "Spiral") };

    public static readonly MetricParameter PatternWidth = MetricParameter.Number("patternWidth", NumberRange.Positive,
        "Gaussian radius of a hot spot in the disk plane, in units of the metric's length.",
        m => Of(m).PatternWidth, (m, v) => m with { Disk = Of(m) with { PatternWidth = v } })
        with { Group = Group, PerRay = false, Condition = new MetricCondition(Pattern, "Spots") };

    public static readonly MetricParameter Time = MetricParameter.Number("time", NumberRange.Any,
        "Observer time: the coordinate time at which the camera's rays set out, in units of the metric's length (M = GM/c³); "
        + "the pattern is seen as it was at this time less each ray's light travel time. Animate it with a linear track.",
        m => Of(m).Time, (m, v) => m with { Disk = Of(m) with { Time = v } })
        with { Group = Group, PerRay = false, Condition = new MetricCondition(Pattern, "Spiral", "Spots") };

    public static IReadOnlyList<MetricParameter> All { get; } =
        [InnerRadius, OuterRadius, Coloring, Temperature, InnerColor, OuterColor, Intensity, Pattern, PatternCount, PatternContrast, PatternPitch, PatternWidth, Time];

    /// <summary>outerRadius &gt; innerRadius, for a metric that has a disk; a spiral's contrast ≤ 1 and pitch ≤ 90°.</summary>
    public static IEnumerable<MetricProblem> CrossCheck(MetricDesc m, Func<MetricParameter, string> name)
    {
        if (m.Disk is not { } d) yield break;
        if (!(d.OuterRadius > d.InnerRadius))
            yield return new MetricProblem(OuterRadius,
                string.Create(CultureInfo.InvariantCulture, $"{name(OuterRadius)} ({d.OuterRadius:R}) must exceed {name(InnerRadius)} ({d.InnerRadius:R})"),
                $"make {name(InnerRadius)} < {name(OuterRadius)}", [InnerRadius, OuterRadius]);
        if (d.Pattern != DiskPatternKind.Spiral) yield break;
        // Above 1 the arms' troughs would emit negative light.
        if (d.PatternContrast > 1)
            yield return new MetricProblem(PatternContrast,
                string.Create(CultureInfo.InvariantCulture, $"{name(PatternContrast)} ({d.PatternContrast:R}) of spiral arms must be at most 1 (the emissivity 1 ± contrast stays ≥ 0)"),
                $"use a value in 0..1, or {name(Pattern)} \"Spots\" for features brighter than twice the disk", [PatternContrast]);
        if (d.PatternPitch > 90)
            yield return new MetricProblem(PatternPitch,
                string.Create(CultureInfo.InvariantCulture, $"{name(PatternPitch)} ({d.PatternPitch:R}) must be at most 90 degrees"),
                "use an angle in (0, 90]: 90 gives radial spokes, smaller angles wind the arms tighter", [PatternPitch]);
    }

    /// <summary>The metric's disk, or the default one (the values a disk key starts from).</summary>
    private static AccretionDiskDesc Of(MetricDesc m) => m.Disk ?? new AccretionDiskDesc();
}
