using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Fields;

public class FieldSystemTests
{
    private static readonly Affine3 Skewed = Affine3.FromTrs(new Double3(0.3, -0.4, 0.2), new Double3(25, -40, 70), new Double3(1.6, 0.7, 1.2));

    public static IEnumerable<object[]> Cases()
    {
        var shapes = new[] { ("sphere", FieldShapeType.SphereRadial, FieldFlags.None), ("box", FieldShapeType.BoxVolume, FieldFlags.None), ("slab", FieldShapeType.BoxVolume, FieldFlags.SlabY) };
        var curves = new (FieldCurveType Curve, double A, double B, double C)[]
        {
            (FieldCurveType.Linear, 0.7, -0.5, 0), (FieldCurveType.Polynomial, 0.4, 0.6, -1.1), (FieldCurveType.Power, 0.8, 2.5, 0.1),
            (FieldCurveType.Exponential, 0.9, 2.2, -0.05), (FieldCurveType.Luneburg, 0, 0, 0), (FieldCurveType.MaxwellFishEye, 0, 0, 0),
            (FieldCurveType.Eaton, 0, 0, 0),
        };
        foreach (var (name, shape, flags) in shapes)
        foreach (var c in curves)
        foreach (bool skew in new[] { false, true })
        {
            if (c.Curve >= FieldCurveType.Luneburg && flags == FieldFlags.SlabY) continue; // lens profiles are radial
            yield return [name, shape, flags, c.Curve, c.A, c.B, c.C, skew];
        }
    }

    [Theory]
    [MemberData(nameof(Cases))]
    public void GradientMatchesCentralDifferences(string name, FieldShapeType shape, FieldFlags flags, FieldCurveType curve,
        double a, double b, double c, bool skew)
    {
        const double rOuter = 1.2, rInner = 0.25, profileRadius = 0.9;
        Affine3 xf = skew ? Skewed : Affine3.Identity;
        var desc = new FieldSourceDesc
        {
            Path = name, Shape = shape, Flags = flags, Curve = curve, A = a, B = b, C = c, Amplitude = curve == FieldCurveType.MaxwellFishEye ? 1.7 : 0.3,
            RInner = curve >= FieldCurveType.Luneburg ? 0 : rInner, ROuter = rOuter, ProfileRadius = profileRadius, WorldFromLocal = xf,
        };
        FieldSystem field = TransportHarness.Snapshot(desc).FieldSystem;
        Affine3 local = xf.Inverse();
        var rng = new Random(curve.GetHashCode() * 31 + (int)shape * 7 + (skew ? 1 : 0));
        const double eps = 1e-6, margin = 1e-3;
        int checkedPoints = 0;
        for (int i = 0; i < 400; i++)
        {
            Double3 q = RandomFields.InBall(rng, 1.3 * rOuter) ;
            if (q.MaxAbsComponent() > 1.3 * rOuter) continue;
            if (NearKink(q, shape, flags, curve, rOuter, rInner, profileRadius, margin)) continue;
            Double3 p = xf.TransformPoint(q);
            double n = field.IndexAt(p, out Double3 g);
            Double3 fd = default;
            for (int axis = 0; axis < 3; axis++)
            {
                var e = new Double3(axis == 0 ? eps : 0, axis == 1 ? eps : 0, axis == 2 ? eps : 0);
                double d = (field.IndexAt(p + e, out _) - field.IndexAt(p - e, out _)) / (2 * eps);
                fd += new Double3(axis == 0 ? d : 0, axis == 1 ? d : 0, axis == 2 ? d : 0);
            }
            // Central differences: truncation ε²|∂³n|/6 ≲ 1e-11 here, rounding ~1e-16/ε = 1e-10; 1e-7 leaves 1000×
            // margin while any chain-rule slip (L for Lᵀ under rotation + non-uniform scale, a lost 1/span) is O(|∇n|).
            Assert.True((fd - g).Length() <= 1e-7 * (1 + g.Length()), $"{name}/{curve}/skew={skew} at q={q}: ∇n {g} vs FD {fd}");
            Assert.True(n > 0);
            checkedPoints++;
        }
        Assert.True(checkedPoints > 100, $"only {checkedPoints} points away from kinks");
    }

    /// <summary>Points within <paramref name="m"/> (local units; the FD stencil moves ≤ 2e-6 locally) of a kink or jump of n.</summary>
    private static bool NearKink(Double3 q, FieldShapeType shape, FieldFlags flags, FieldCurveType curve, double rOuter, double rInner,
        double profileRadius, double m)
    {
        double ax = Math.Abs(q.X), ay = Math.Abs(q.Y), az = Math.Abs(q.Z);
        double boxRho = q.MaxAbsComponent();
        if (Math.Abs(boxRho - rOuter) < m) return true; // box support faces (also bounds the sphere's box)
        if (shape == FieldShapeType.SphereRadial)
        {
            double rho = q.Length();
            return Math.Abs(rho - rOuter) < m || Math.Abs(rho - rInner) < m || rho < 0.05 ||
                   Math.Abs(rho - profileRadius) < m;
        }
        if ((flags & FieldFlags.SlabY) != 0) return Math.Abs(Math.Abs(q.Y) - rOuter) < m;
        // |q|∞ switches axis where the two largest components tie; components change sign at 0.
        double hi = Math.Max(ax, Math.Max(ay, az)), mid = ax + ay + az - hi - Math.Min(ax, Math.Min(ay, az));
        return hi - mid < m || hi < 0.05 || Math.Abs(boxRho - rInner) < m || Math.Abs(boxRho - profileRadius) < m;
    }

    [Fact]
    public void OverlappingFieldsAddTheirContributions()
    {
        var rng = new Random(5);
        foreach (int count in new[] { 3, 7 }) // 3: linear scan; 7 (> 4): the FieldTLAS candidate path
        {
            FieldSourceDesc[] fields = RandomFields.Scene(rng, count);
            SceneSnapshot all = TransportHarness.Snapshot(fields);
            var singles = Array.ConvertAll(fields, f => TransportHarness.Snapshot(f).FieldSystem);
            for (int i = 0; i < 300; i++)
            {
                Double3 p = RandomFields.InBall(rng, 2.5);
                double n = all.FieldSystem.IndexAt(p, out Double3 g);
                double sum = 1;
                Double3 gSum = default;
                foreach (FieldSystem s in singles) { sum += s.IndexAt(p, out Double3 gi) - 1; gSum += gi; }
                // Same terms, possibly summed in another order: a few ulps.
                Assert.Equal(sum, n, 13);
                Assert.True((g - gSum).Length() <= 1e-13 * (1 + g.Length()));
            }
        }
    }

    [Fact]
    public void GordonMetricNegatesTheContribution()
    {
        var rng = new Random(6);
        for (int f = 0; f < 8; f++)
        {
            FieldSourceDesc grin = RandomFields.Continuous(rng, "f");
            var gordon = new FieldSourceDesc
            {
                Path = grin.Path, Model = MetricModel.GordonMetric, Shape = grin.Shape, Curve = grin.Curve, A = grin.A, B = grin.B, C = grin.C,
                RInner = grin.RInner, ROuter = grin.ROuter, Amplitude = grin.Amplitude, ProfileRadius = grin.ProfileRadius,
                Flags = grin.Flags, WorldFromLocal = grin.WorldFromLocal,
            };
            FieldSystem a = TransportHarness.Snapshot(grin).FieldSystem, b = TransportHarness.Snapshot(gordon).FieldSystem;
            int inside = 0;
            for (int i = 0; i < 200; i++)
            {
                Double3 p = RandomFields.InBall(rng, 2);
                double na = a.IndexAt(p, out Double3 ga), nb = b.IndexAt(p, out Double3 gb);
                // n = 1 + δn is rounded once on each side, so δn recovered as n − 1 agrees to ~2 ulp(1).
                Assert.True(Math.Abs((nb - 1) + (na - 1)) <= 5e-16, $"δn {na - 1:R} vs Gordon {nb - 1:R}");
                Assert.Equal(-ga, gb);
                if (na != 1) inside++;
            }
            Assert.True(inside > 0, "some probes must fall inside the field");
        }
    }

    [Fact]
    public void BoxVolumeIsARealBox()
    {
        // Linear f = 1 − u over the box radius u = |q|∞ / rOuter: δn = amplitude·(1 − |q|∞).
        var box = new FieldSourceDesc { Path = "box", Shape = FieldShapeType.BoxVolume, Curve = FieldCurveType.Linear, A = 1, B = -1, Amplitude = 0.25, ROuter = 1 };
        var sphere = new FieldSourceDesc { Path = "ball", Shape = FieldShapeType.SphereRadial, Curve = FieldCurveType.Linear, A = 1, B = -1, Amplitude = 0.25, ROuter = 1 };
        FieldSystem b = TransportHarness.Snapshot(box).FieldSystem, s = TransportHarness.Snapshot(sphere).FieldSystem;
        var corner = new Double3(0.9, -0.9, 0.9); // inside the cube, |x| = 1.56 outside the inscribed ball
        Assert.Equal(1 + 0.25 * 0.1, b.IndexAt(corner, out Double3 g), 14);
        Assert.Equal(new Double3(-0.25, 0, 0), g); // ties go to the lowest axis: ρ = |x|, sign +
        Assert.Equal(1, s.IndexAt(corner, out _));
        foreach (Double3 outside in new[] { new Double3(1.05, 0, 0), new Double3(0.5, -1.001, 0.2), new Double3(0.99, 0.99, 1.01) })
        {
            Assert.Equal(1, b.IndexAt(outside, out Double3 go));
            Assert.Equal(default, go);
        }
        // Non-cubic through the transform: scale (2, 1, 0.5) makes the support the box 2 × 1 × 0.5 (half-sizes).
        FieldSystem stretched = TransportHarness.Snapshot(new FieldSourceDesc
        {
            Path = "s", Shape = FieldShapeType.BoxVolume, Curve = FieldCurveType.Linear, A = 1, B = -1, Amplitude = 0.25, ROuter = 1,
            WorldFromLocal = Affine3.FromTrs(default, default, new Double3(2, 1, 0.5)),
        }).FieldSystem;
        Assert.Equal(1 + 0.25 * (1 - 0.95), stretched.IndexAt(new Double3(1.9, 0.5, 0.2), out _), 14);
        Assert.Equal(1, stretched.IndexAt(new Double3(1.9, 0.5, 0.55), out _));
    }
}
