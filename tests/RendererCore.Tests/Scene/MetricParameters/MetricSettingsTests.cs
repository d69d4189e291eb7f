using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Scene.MetricParameters;

/// <summary>
/// The KEY=VALUE interface for Research Mode: <see cref="MetricSettings.TryApply(MetricDesc, string, string, out MetricDesc, out string)"/>
/// parses and checks like the scene reader, and <see cref="MetricSettings.EffectiveValues"/> lists every parameter in
/// effect so that applying the list to a bare metric of the same type rebuilds it exactly.
/// </summary>
public class MetricSettingsTests
{
    private static readonly MetricDesc Kerr = new() { Kind = MetricKind.Kerr };
    private static readonly MetricDesc Ellis = new() { Kind = MetricKind.Ellis };

    private static MetricDesc Apply(MetricDesc m, string key, string text)
    {
        Assert.True(MetricSettings.TryApply(m, key, text, out MetricDesc result, out string error), error);
        return result;
    }

    private static string Refused(MetricDesc m, params (string, string)[] settings)
    {
        Assert.False(MetricSettings.TryApply(m, settings, out MetricDesc result, out string error));
        Assert.Same(m, result);
        return error;
    }

    [Fact]
    public void AppliesValuesOfEveryType()
    {
        Assert.Equal(0.9, Apply(Kerr, "spin", "0.9").Spin);
        Assert.Equal(123, Apply(Kerr, "maxSteps", "123").MaxSteps);
        Assert.False(Apply(Kerr, "redshift", "false").Redshift);
        Assert.Equal(ObserverKind.Zamo, Apply(Kerr, "observer.kind", "ZAMO").Observer);
        Assert.Equal(IntegratorKind.RK4, Apply(Kerr, "integrator", "rk4").Integrator);
        MetricDesc radius = Apply(Apply(Kerr, "disk.coloring", "Radius"), "disk.innerColor", "1, 0.5,0");
        Assert.Equal(new Double3(1, 0.5, 0), radius.Disk!.InnerColor);
        Assert.Equal(DiskColoring.Radius, radius.Disk.Coloring);
        MetricDesc expression = Apply(new MetricDesc { Kind = MetricKind.Expression }, "components", "-1; 0;0;0; 1;0;0; 1;0; 1");
        Assert.Equal(["-1", "0", "0", "0", "1", "0", "0", "1", "0", "1"], expression.Components);
    }

    [Fact]
    public void RefusesValuesOutOfRangeOrUnreadable()
    {
        Assert.StartsWith("tolerance must be at least 1E-14 (got 0); use a value of 1E-14 or more", Refused(Kerr, ("tolerance", "0")));
        Assert.StartsWith("projectEvery must not be negative (got -1)", Refused(Kerr, ("projectEvery", "-1")));
        Assert.StartsWith("maxSteps must be at least 1 (got 0)", Refused(Kerr, ("maxSteps", "0")));
        Assert.Equal("maxSteps: '1.5' is not a whole number", Refused(Kerr, ("maxSteps", "1.5")));
        Assert.Equal("spin: 'fast' is not a finite number", Refused(Kerr, ("spin", "fast")));
        Assert.Equal("spin: 'NaN' is not a finite number", Refused(Kerr, ("spin", "NaN")));
        Assert.Equal("integrator: 'Euler' is not one of RK4, RKF45, DOPRI5", Refused(Kerr, ("integrator", "Euler")));
        Assert.StartsWith("components must be 10 formulas, not 2", Refused(new MetricDesc { Kind = MetricKind.Expression }, ("components", "1; 2")));
        Assert.StartsWith("disk.innerColor must have three finite components ≥ 0",
            Refused(Kerr, ("disk.coloring", "Radius"), ("disk.innerColor", "1,-1,0")));
        Assert.StartsWith("unknown metric key 'spinn'; a Kerr metric takes: mass, spin, integrator", Refused(Kerr, ("spinn", "1")));
        Assert.Equal("spin is given twice; give it once", Refused(Kerr, ("spin", "0.1"), ("spin", "0.2")));
    }

    /// <summary>A key the metric does not use is refused with the metric's type and the keys it takes.</summary>
    [Fact]
    public void RefusesKeysThatDoNotApply()
    {
        string spin = Refused(Ellis, ("spin", "0.5"));
        Assert.StartsWith("spin applies only to Kerr and KerrBL metrics, not to Ellis; remove it, or change the metric type; Ellis takes: throatRadius, integrator,", spin);
        Assert.DoesNotContain("horizonMargin", spin);
        Assert.Contains("horizonMargin applies only to Schwarzschild, Kerr, KerrBL and Expression metrics, not to Ellis", Refused(Ellis, ("horizonMargin", "0.1")));
        Assert.StartsWith("observer.orbitRadius applies only when observer.kind is circular, not static; remove it, or set observer.kind to circular",
            Refused(Kerr, ("observer.orbitRadius", "20")));
        Assert.StartsWith("disk.temperature applies only when disk.coloring is Blackbody, not Radius",
            Refused(Kerr, ("disk.coloring", "radius"), ("disk.temperature", "5000")));
        Assert.StartsWith("disk.innerColor applies only when disk.coloring is Radius, not Blackbody", Refused(Kerr, ("disk.innerColor", "1,1,1")));
    }

    /// <summary>Several at once apply in documentation order and are cross-checked together, whatever their order.</summary>
    [Fact]
    public void AppliesSeveralInDocumentationOrderAndCrossChecksAtTheEnd()
    {
        Assert.True(MetricSettings.TryApply(Kerr, [("observer.orbitRadius", "20"), ("observer.kind", "circular"), ("spin", "1.5"), ("mass", "2")],
            out MetricDesc m, out string error), error);
        Assert.Equal((ObserverKind.Circular, 20.0, 1.5, 2.0), (m.Observer, m.OrbitRadius, m.Spin, m.Mass));
        Assert.Equal("spin 1.5 exceeds the mass 1 (a naked singularity); use |spin| ≤ mass", Refused(Kerr, ("spin", "1.5")));
        // One disk key on a metric without a disk makes the default disk, whose outer radius (20) then must exceed it.
        Assert.Equal("disk.outerRadius (20) must exceed disk.innerRadius (30); make disk.innerRadius < disk.outerRadius",
            Refused(Kerr, ("disk.innerRadius", "30")));
        Assert.True(MetricSettings.TryApply(Kerr, [("disk.outerRadius", "40"), ("disk.innerRadius", "30")], out MetricDesc disk, out error), error);
        Assert.Equal((30.0, 40.0), (disk.Disk!.InnerRadius, disk.Disk.OuterRadius));
    }

    [Fact]
    public void EffectiveValuesListWhatIsInEffect()
    {
        Assert.Equal(["mass", "spin", "integrator", "tolerance", "step", "maxSteps", "escapeRadius", "horizonMargin", "maxStepFraction",
            "projectEvery", "observer.kind", "redshift"], MetricSettings.EffectiveValues(Kerr).Select(v => v.Key));
        Assert.Equal([("throatRadius", "1"), ("integrator", "DOPRI5"), ("tolerance", "1E-08")], MetricSettings.EffectiveValues(Ellis).Take(3));
        // A circular observer adds its orbit radius; a Radius-coloured disk its colours instead of a temperature.
        MetricDesc m = Kerr with { Observer = ObserverKind.Circular, Disk = new AccretionDiskDesc { Coloring = DiskColoring.Radius } };
        string[] keys = MetricSettings.EffectiveValues(m).Select(v => v.Key).ToArray();
        Assert.Contains("observer.orbitRadius", keys);
        Assert.Equal(["disk.innerRadius", "disk.outerRadius", "disk.coloring", "disk.innerColor", "disk.outerColor", "disk.intensity", "disk.pattern"], keys.Where(k => k.StartsWith("disk.")));
        // A spiral adds its count, contrast, pitch and the observer time; spots their width instead of a pitch.
        string[] Pattern(DiskPatternKind kind) => MetricSettings.EffectiveValues(m with { Disk = m.Disk! with { Pattern = kind } })
            .Select(v => v.Key).Where(k => k.StartsWith("disk.pattern", StringComparison.Ordinal) || k == "disk.time").ToArray();
        Assert.Equal(["disk.pattern", "disk.patternCount", "disk.patternContrast", "disk.patternPitch", "disk.time"], Pattern(DiskPatternKind.Spiral));
        Assert.Equal(["disk.pattern", "disk.patternCount", "disk.patternContrast", "disk.patternWidth", "disk.time"], Pattern(DiskPatternKind.Spots));
    }

    public static IEnumerable<object[]> Unusual() =>
    [
        [new MetricDesc { Kind = MetricKind.KerrBL, Mass = 0.1 + 0.2, Spin = -0.1 / 3, Tolerance = 3.7e-11, Observer = ObserverKind.Circular, OrbitRadius = Math.PI,
            Redshift = false, Disk = new AccretionDiskDesc { InnerRadius = 1e-300, OuterRadius = 1e300, Temperature = 12345.678 } }],
        [new MetricDesc { Kind = MetricKind.Interstellar, Rho = 2.5, HalfLength = 0.1, LensingMass = 7, Integrator = IntegratorKind.RKF45,
            MaxSteps = 7, ProjectEverySteps = 0, Disk = new AccretionDiskDesc { Coloring = DiskColoring.Radius, InnerColor = new(0.1, 0.2, 0.3), OuterColor = new(4, 5, 6) } }],
        [new MetricDesc { Kind = MetricKind.Expression, Components = ["-1", "0", "0", "0", "1 + x^2", "0", "0", "1", "atan2(y, x)", "1"], HorizonRadius = 1.25 }],
    ];

    /// <summary>
    /// Round trip: the listed values, applied to a bare metric of the same type, rebuild every parameter exactly
    /// (bit for bit: "R" formatting round-trips doubles) — the property a configuration hash relies on.
    /// </summary>
    [Theory]
    [MemberData(nameof(Unusual))]
    public void EffectiveValuesRebuildTheMetricExactly(MetricDesc m)
    {
        IReadOnlyList<(string Key, string Value)> values = MetricSettings.EffectiveValues(m);
        Assert.True(MetricSettings.TryApply(new MetricDesc { Kind = m.Kind }, values, out MetricDesc rebuilt, out string error), error);
        Assert.Equal(values, MetricSettings.EffectiveValues(rebuilt));
        foreach (MetricParameter p in MetricParameterTable.InEffect(m))
            if (p.Type is MetricValueType.Number) Assert.Equal(BitConverter.DoubleToInt64Bits(p.Get(m).Number), BitConverter.DoubleToInt64Bits(p.Get(rebuilt).Number));
        Assert.Equal(m with { Components = null }, rebuilt with { Components = null });
        Assert.Equal(m.Components, rebuilt.Components);
    }
}
