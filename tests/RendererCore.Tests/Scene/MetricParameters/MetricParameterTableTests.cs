using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Scene.MetricParameters;

/// <summary>
/// The metric parameter declarations: which keys each metric type has (against the list of the format's design,
/// issue 20), and that every getter and with-er reads and writes its own property of <see cref="MetricDesc"/> and no other.
/// </summary>
public class MetricParameterTableTests
{
    public static IEnumerable<object[]> Kinds() => Enum.GetValues<MetricKind>().Select(k => new object[] { k });
    public static IEnumerable<object[]> Parameters() => MetricParameterTable.All.Select(p => new object[] { p.Key });

    /// <summary>Each type's own keys as the design lists them; everything else is shared.</summary>
    [Theory]
    [InlineData(MetricKind.Minkowski, new string[0])]
    [InlineData(MetricKind.Schwarzschild, new[] { "mass" })]
    [InlineData(MetricKind.Kerr, new[] { "mass", "spin" })]
    [InlineData(MetricKind.KerrBL, new[] { "mass", "spin" })]
    [InlineData(MetricKind.Ellis, new[] { "throatRadius" })]
    [InlineData(MetricKind.Interstellar, new[] { "rho", "halfLength", "lensingMass" })]
    [InlineData(MetricKind.Expression, new[] { "components", "horizonRadius" })]
    public void EachTypeHasItsOwnKeysAndTheSharedOnes(MetricKind kind, string[] own)
    {
        string[] keys = MetricSettings.KeysFor(kind).ToArray();
        string[] shared = ["integrator", "tolerance", "step", "maxSteps", "escapeRadius", "maxStepFraction", "projectEvery",
            "observer.kind", "observer.orbitRadius", "redshift", "disk.innerRadius", "disk.outerRadius", "disk.coloring",
            "disk.temperature", "disk.innerColor", "disk.outerColor", "disk.intensity", "disk.pattern", "disk.patternCount",
            "disk.patternContrast", "disk.patternPitch", "disk.patternWidth", "disk.time"];
        bool horizon = kind is MetricKind.Schwarzschild or MetricKind.Kerr or MetricKind.KerrBL or MetricKind.Expression;
        string[] expected = [.. own, .. shared, .. (horizon ? new[] { "horizonMargin" } : [])];
        Assert.Equal(expected.Order(), keys.Order());
    }

    /// <summary>
    /// Setting one parameter to another valid value changes exactly one property of <see cref="MetricDesc"/> (of its
    /// disk, for a disk key), named after the key, and no other parameter's value; the default then restores the
    /// original. Found by reflection, independently of the declarations.
    /// </summary>
    [Theory]
    [MemberData(nameof(Parameters))]
    public void WithSetsOnlyItsOwnPropertyAndGetReadsIt(string key)
    {
        MetricParameter p = MetricParameterTable.Find(key)!;
        var start = new MetricDesc { Disk = new AccretionDiskDesc() };
        MetricValue other = OtherValue(p);
        MetricDesc changed = p.With(start, other);
        Assert.Equal(p.Format(other), p.Format(p.Get(changed)));

        (object before, object after) = p.Group == DiskParameters.Group ? ((object)start.Disk, (object)changed.Disk!) : (start, changed);
        string[] differing = Differing(before, after);
        string property = Assert.Single(differing);
        string expectedName = p == ObserverParameters.Kind ? "Observer" : char.ToUpperInvariant(p.Leaf[0]) + p.Leaf[1..];
        Assert.StartsWith(expectedName, property);

        foreach (MetricParameter q in MetricParameterTable.All.Where(q => q != p))
            Assert.Equal(q.Format(q.Get(start)), q.Format(q.Get(changed)));
        Assert.Equal(start, p.With(changed, p.Default) with { Components = start.Components });
    }

    [Fact]
    public void DefaultsAreTheDescriptionsDefaults()
    {
        // A few spelled out: the table must not re-type them.
        Assert.Equal("1E-08", GeodesicParameters.Tolerance.Format(GeodesicParameters.Tolerance.Default));
        Assert.Equal("20", DiskParameters.OuterRadius.Format(DiskParameters.OuterRadius.Default));
        Assert.Equal("static", ObserverParameters.Kind.Format(ObserverParameters.Kind.Default));
        Assert.Equal(new MetricDesc().MaxStepFraction, GeodesicParameters.MaxStepFraction.Default.Number);
        Assert.Equal(new AccretionDiskDesc().InnerColor, DiskParameters.InnerColor.Default.Color);
    }

    [Fact]
    public void TraceOptionsAndReportNamesFollowTheKeys()
    {
        Assert.Equal("--throat-radius", EllisParameters.ThroatRadius.TraceOption);
        Assert.Equal("--max-step-fraction", GeodesicParameters.MaxStepFraction.TraceOption);
        Assert.Equal("--lensing-mass", InterstellarParameters.LensingMass.TraceOption);
        Assert.Equal("--tol", GeodesicParameters.Tolerance.TraceOption);
        Assert.Equal("--observer", ObserverParameters.Kind.TraceOption);
        Assert.Equal("--orbit-radius", ObserverParameters.OrbitRadius.TraceOption);
        Assert.Equal("--disk", DiskParameters.InnerRadius.TraceOption);
        Assert.Null(DiskParameters.Temperature.TraceOption);
        Assert.Equal("disk_inner_radius", DiskParameters.InnerRadius.JsonName);
        Assert.Equal("orbit_radius", ObserverParameters.OrbitRadius.JsonName);
        Assert.Equal("observer.orbitRadius", ObserverParameters.OrbitRadius.Key);
    }

    /// <summary>A value of <paramref name="p"/>'s type, in range, that is not its default.</summary>
    private static MetricValue OtherValue(MetricParameter p)
    {
        MetricValue d = p.Default;
        return p.Type switch
        {
            MetricValueType.Number => MetricValue.OfNumber(d.Number + 1.5),
            MetricValueType.WholeNumber => MetricValue.OfWholeNumber(d.WholeNumber + 3),
            MetricValueType.Boolean => MetricValue.OfBoolean(!d.Boolean),
            MetricValueType.Choice => MetricValue.OfChoice(p.Choices.First(c => c != p.Format(d))),
            MetricValueType.Color => MetricValue.OfColor(new Double3(0.25, 0.5, 2)),
            _ => MetricValue.OfFormulas(Enumerable.Repeat("1", p.FormulaCount).ToArray()),
        };
    }

    private static string[] Differing(object a, object b) => a.GetType().GetProperties(BindingFlags.Public | BindingFlags.Instance)
        .Where(pi => !Equals(pi.GetValue(a), pi.GetValue(b))).Select(pi => pi.Name).ToArray();
}
