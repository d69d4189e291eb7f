using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry.Primitives;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Geometry;

public class UnitSphereTests
{
    [Theory]
    [InlineData(0.0, 0.0)]
    [InlineData(0.3, -0.4)]
    [InlineData(-0.9, 0.1)]
    [InlineData(0.7, 0.7)]
    public void AxisAlignedRayMatchesClosedForm(double x0, double y0)
    {
        // Ray along +z from z = −5: enters where z = −√(1 − x0² − y0²).
        double zc = Math.Sqrt(1 - x0 * x0 - y0 * y0);
        Assert.True(UnitSphere.Intersect(new Double3(x0, y0, -5), new Double3(0, 0, 10), 0, 1, out PrimitiveHit hit));
        // 1e-14: a few roundings of O(1) quantities.
        Assert.Equal((5 - zc) / 10, hit.T, 1e-14);
        Assert.True((hit.LocalNormal - new Double3(x0, y0, -zc)).Length() < 1e-14);
    }

    [Fact]
    public void FromInsideHitsTheExitWithOutwardNormal()
    {
        Assert.True(UnitSphere.Intersect(Double3.Zero, new Double3(0, 2, 0), 0, 1, out PrimitiveHit hit));
        Assert.Equal(0.5, hit.T, 15);
        Assert.Equal(Double3.UnitY, hit.LocalNormal);
        Assert.True(Double3.Dot(hit.LocalNormal, new Double3(0, 2, 0)) > 0); // exiting
    }

    [Fact]
    public void FarOriginStaysAccurate()
    {
        // b² − ac cancels completely here in the textbook formula (b² ≈ 4e32, ulp ≈ 4e16 > the true
        // discriminant 2.56e16); the perpendicular-foot form is exact. Expected hit z = −0.8.
        var o = new Double3(0.6, 0, -1e8);
        var d = new Double3(0, 0, 2e8);
        Assert.True(UnitSphere.Intersect(o, d, 0, 1, out PrimitiveHit hit));
        double z = o.Z + d.Z * hit.T;
        // 1e-7: z = −1e8 + T·2e8 carries an absolute rounding of ~2e8·1.1e-16 ≈ 2e-8.
        Assert.Equal(-0.8, z, 1e-7);
        Assert.True((hit.LocalNormal - new Double3(0.6, 0, -0.8)).Length() < 1e-7);
    }

    [Fact]
    public void TangentTouchIsAHitAndJustAboveIsAMiss()
    {
        Assert.True(UnitSphere.Intersect(new Double3(-2, 1, 0), new Double3(4, 0, 0), 0, 1, out PrimitiveHit hit));
        Assert.Equal(0.5, hit.T, 15);
        Assert.Equal(Double3.UnitY, hit.LocalNormal);
        Assert.False(UnitSphere.Intersect(new Double3(-2, 1 + 1e-9, 0), new Double3(4, 0, 0), 0, 1, out _));
    }

    [Fact]
    public void StartingOnTheSurface()
    {
        var o = new Double3(1, 0, 0);
        // tMin = 0 is a closed range: the starting point itself is reported...
        Assert.True(UnitSphere.Intersect(o, Double3.UnitX, 0, 1, out PrimitiveHit h0));
        Assert.Equal(0.0, h0.T);
        // ...so leaving the surface needs tMin > 0: outward finds nothing, inward finds the far side.
        double tMin = PrimitiveEpsilon.SelfIntersectionTMin(o, Double3.UnitX);
        Assert.False(UnitSphere.Intersect(o, Double3.UnitX, tMin, 10, out _));
        Assert.True(UnitSphere.Intersect(o, -Double3.UnitX, tMin, 10, out PrimitiveHit h1));
        Assert.Equal(2.0, h1.T, 14);
        Assert.Equal(-Double3.UnitX, h1.LocalNormal);
    }

    [Fact]
    public void SegmentsEndingShortOrZeroLengthMiss()
    {
        Assert.False(UnitSphere.Intersect(new Double3(0, 0, -5), new Double3(0, 0, 1), 0, 1, out _)); // stops at z = −4
        Assert.False(UnitSphere.Intersect(new Double3(0, 0, 0.5), Double3.Zero, 0, 1, out _));
    }

    [Fact]
    public void UvReconstructsTheHitPoint()
    {
        var rng = new Random(4);
        for (int i = 0; i < 200; i++)
        {
            Double3 dir = new Double3(rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5).Normalized();
            Assert.True(UnitSphere.Intersect(dir * 3, -dir * 3, 0, 1, out PrimitiveHit hit));
            Assert.InRange(hit.U, 0, 1);
            Assert.InRange(hit.V, 0, 1);
            double phi = 2 * Math.PI * hit.U, y = Math.Sin(Math.PI * (hit.V - 0.5)), rho = Math.Sqrt(1 - y * y);
            var p = new Double3(rho * Math.Cos(phi), y, rho * Math.Sin(phi));
            // 1e-7: asin loses precision near the poles (error ~ √ε there); elsewhere it is ~1e-15.
            Assert.True((p - hit.LocalNormal).Length() < 1e-7);
            Assert.True((dir - hit.LocalNormal).Length() < 1e-12);
        }
    }

    [Fact]
    public void RandomSegmentsAgreeWithImplicitOracle()
    {
        var rng = new Random(12345);
        int compared = 0, hits = 0, insideStarts = 0;
        for (int i = 0; i < 2000; i++)
        {
            double spread = rng.Next(4) == 0 ? 0.8 : 3;
            var o = new Double3(spread * (2 * rng.NextDouble() - 1), spread * (2 * rng.NextDouble() - 1), spread * (2 * rng.NextDouble() - 1));
            Double3 dir = new Double3(rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5).Normalized();
            Double3 d = dir * (0.3 + 6 * rng.NextDouble());
            double tMin = rng.Next(2) == 0 ? 0 : 0.3 * rng.NextDouble();
            double tMax = 0.7 + 0.3 * rng.NextDouble();
            double G(double t) { Double3 p = o + d * t; return Double3.Dot(p, p) - 1; }

            ImplicitOracle.Crossing expected = ImplicitOracle.FirstCrossingConvex(G, tMin, tMax);
            bool got = UnitSphere.Intersect(o, d, tMin, tMax, out PrimitiveHit hit);
            // Margin < 1e-9: grazing or ending within rounding of the surface; either answer is defensible.
            if (expected.Margin < 1e-9) continue;
            compared++;
            Assert.Equal(expected.Hit, got);
            if (!got) continue;
            hits++;
            if (expected.StartsInside) insideStarts++;

            // Root conditioning: δt ≈ δg/|g'|; with |g'| ≥ 1e-3 and δg ~ 1e-14 the two agree to ~1e-11.
            if (Math.Abs(ImplicitOracle.Slope(G, expected.T)) >= 1e-3)
                Assert.True(Math.Abs(hit.T - expected.T) < 1e-10, $"case {i}: {hit.T} vs {expected.T}");
            Double3 p = o + d * hit.T;
            Assert.Equal(1.0, hit.LocalNormal.Length(), 12);
            Assert.True(Double3.Dot(hit.LocalNormal, p) > 0); // outward
            Assert.True((hit.LocalNormal - p).Length() < 1e-6); // on the unit sphere the normal is the point
            Assert.Equal(expected.StartsInside, Double3.Dot(hit.LocalNormal, d) > 0);
            Assert.True(UnitSphere.LocalBounds.Expanded(1e-12).Contains(p));
        }
        // Keep the test meaningful: most cases decided, a fair share of hits, inside starts covered.
        Assert.True(compared > 1900 && hits > 400 && insideStarts > 50, $"{compared} {hits} {insideStarts}");
    }
}
