using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry.Primitives;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Geometry;

public class UnitBoxTests
{
    [Fact]
    public void AxisAlignedEntryMatchesClosedForm()
    {
        Assert.True(UnitBox.Intersect(new Double3(0.1, 0.2, -3), new Double3(0, 0, 1), 0, 10, out PrimitiveHit hit));
        Assert.Equal(2.5, hit.T, 15);
        Assert.Equal(new Double3(0, 0, -1), hit.LocalNormal);
        // Face −z: U along x, V along y, both shifted by 0.5.
        Assert.Equal(0.6, hit.U, 15);
        Assert.Equal(0.7, hit.V, 15);
    }

    [Fact]
    public void FromInsideHitsTheExitFace()
    {
        Assert.True(UnitBox.Intersect(Double3.Zero, new Double3(0, 0, -2), 0, 1, out PrimitiveHit hit));
        Assert.Equal(0.25, hit.T, 15);
        Assert.Equal(new Double3(0, 0, -1), hit.LocalNormal);
    }

    [Fact]
    public void EdgeHitPicksTheLowestTiedAxis()
    {
        Assert.True(UnitBox.Intersect(new Double3(-1, -1, 0), new Double3(1, 1, 0), 0, 1, out PrimitiveHit hit));
        Assert.Equal(0.5, hit.T, 15);
        Assert.Equal(new Double3(-1, 0, 0), hit.LocalNormal);
    }

    [Fact]
    public void ParallelRays()
    {
        // Outside the x slab: miss without NaN trouble from the zero component.
        Assert.False(UnitBox.Intersect(new Double3(0.6, 0, -3), new Double3(0, 0, 1), 0, 10, out _));
        // Running along the face plane x = 0.5 (closed box): touches the −z face edge.
        Assert.True(UnitBox.Intersect(new Double3(0.5, 0, -3), new Double3(0, 0, 1), 0, 10, out PrimitiveHit hit));
        Assert.Equal(2.5, hit.T, 15);
        Assert.Equal(new Double3(0, 0, -1), hit.LocalNormal);
        Assert.False(UnitBox.Intersect(Double3.Zero, Double3.Zero, 0, 1, out _));
    }

    [Fact]
    public void StartingOnAFace()
    {
        var o = new Double3(0.5, 0.1, -0.2);
        Assert.False(UnitBox.Intersect(o, Double3.UnitX, PrimitiveEpsilon.SelfIntersectionTMin(o, Double3.UnitX), 10, out _));
        Assert.True(UnitBox.Intersect(o, -Double3.UnitX, PrimitiveEpsilon.SelfIntersectionTMin(o, -Double3.UnitX), 10, out PrimitiveHit hit));
        Assert.Equal(1.0, hit.T, 15);
        Assert.Equal(-Double3.UnitX, hit.LocalNormal);
    }

    /// <summary>Signed "distance" max|p_k| − 0.5: convex, negative inside.</summary>
    private static double F(Double3 p) => Math.Max(Math.Abs(p.X), Math.Max(Math.Abs(p.Y), Math.Abs(p.Z))) - 0.5;

    [Fact]
    public void RandomSegmentsAgreeWithImplicitOracle()
    {
        var rng = new Random(777);
        int compared = 0, hits = 0, insideStarts = 0;
        for (int i = 0; i < 2000; i++)
        {
            double spread = rng.Next(4) == 0 ? 0.45 : 2;
            var o = new Double3(spread * (2 * rng.NextDouble() - 1), spread * (2 * rng.NextDouble() - 1), spread * (2 * rng.NextDouble() - 1));
            Double3 dir = new Double3(rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5).Normalized();
            if (rng.Next(5) == 0) dir = new Double3(dir.X, 0, dir.Z).Normalized(); // some rays with a zero component
            Double3 d = dir * (0.3 + 4 * rng.NextDouble());
            double tMin = rng.Next(2) == 0 ? 0 : 0.3 * rng.NextDouble();
            double tMax = 0.7 + 0.3 * rng.NextDouble();
            double G(double t) => F(o + d * t);

            ImplicitOracle.Crossing expected = ImplicitOracle.FirstCrossingConvex(G, tMin, tMax);
            bool got = UnitBox.Intersect(o, d, tMin, tMax, out PrimitiveHit hit);
            if (expected.Margin < 1e-9) continue; // edge-grazing or ending on the surface: undecidable
            compared++;
            Assert.Equal(expected.Hit, got);
            if (!got) continue;
            hits++;
            if (expected.StartsInside) insideStarts++;
            // F is piecewise linear with slope |d_k| ≥ ~1e-3 in these cases, so δt ≈ 1e-16/1e-3.
            if (Math.Abs(ImplicitOracle.Slope(G, expected.T, 1e-9)) >= 1e-3)
                Assert.True(Math.Abs(hit.T - expected.T) < 1e-10, $"case {i}: {hit.T} vs {expected.T}");

            Double3 p = o + d * hit.T;
            Double3 n = hit.LocalNormal;
            Assert.Equal(1.0, n.Length());
            int axis = Math.Abs(n.X) == 1 ? 0 : Math.Abs(n.Y) == 1 ? 1 : 2;
            Assert.Equal(0.5 * n[axis], p[axis], 9);           // normal belongs to the face that was hit
            Assert.True(Double3.Dot(n, p) > 0);                // outward
            Assert.Equal(expected.StartsInside, Double3.Dot(n, d) > 0);
            Assert.InRange(hit.U, 0, 1);
            Assert.InRange(hit.V, 0, 1);
            Assert.Equal(p[(axis + 1) % 3] + 0.5, hit.U, 9);
            Assert.Equal(p[(axis + 2) % 3] + 0.5, hit.V, 9);
        }
        Assert.True(compared > 1900 && hits > 400 && insideStarts > 50, $"{compared} {hits} {insideStarts}");
    }
}
