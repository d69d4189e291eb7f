using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry.Primitives;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Geometry;

public class PlanarPrimitiveTests
{
    [Fact]
    public void PlaneClosedForms()
    {
        Assert.True(GroundPlane.Intersect(new Double3(1, 2, 3), new Double3(0, -4, 0), 0, 1, out PrimitiveHit hit));
        Assert.Equal(0.5, hit.T);
        Assert.Equal((1.0, 3.0), (hit.U, hit.V));
        Assert.Equal(Double3.UnitY, hit.LocalNormal);

        // From below: still +y; the caller flips for back faces.
        Assert.True(GroundPlane.Intersect(new Double3(0, -1, 0), new Double3(1, 2, 0), 0, 1, out hit));
        Assert.Equal(0.5, hit.T);
        Assert.Equal(0.5, hit.U);
        Assert.Equal(Double3.UnitY, hit.LocalNormal);
    }

    [Fact]
    public void PlaneParallelAndSurfaceStarts()
    {
        Assert.False(GroundPlane.Intersect(new Double3(0, 1, 0), new Double3(1, 0, 1), 0, 100, out _));
        Assert.False(GroundPlane.Intersect(new Double3(0, 0, 0), new Double3(1, 0, 1), 0, 100, out _)); // lying in the plane
        Assert.False(GroundPlane.Intersect(new Double3(0, 1, 0), new Double3(1, -1e-300, 0), 0, 1, out _)); // crosses far beyond tMax
        var o = new Double3(0.3, 0, 0.1);
        var d = new Double3(0.2, 1, 0);
        Assert.True(GroundPlane.Intersect(o, d, 0, 1, out PrimitiveHit h0)); // closed range reports the start...
        Assert.Equal(0.0, h0.T);
        Assert.False(GroundPlane.Intersect(o, d, PrimitiveEpsilon.SelfIntersectionTMin(o, d), 1, out _)); // ...tMin > 0 skips it
    }

    [Fact]
    public void AnnulusClosedForms()
    {
        var down = new Double3(0, -2, 0);
        Assert.False(Annulus.Intersect(new Double3(0, 1, 0), down, 0.3, 0, 1, out _)); // through the hole
        Assert.True(Annulus.Intersect(new Double3(0, 1, 0), down, 0.0, 0, 1, out PrimitiveHit hit)); // full disk
        Assert.Equal(0.5, hit.T);
        Assert.Equal(0.0, hit.V);

        Assert.True(Annulus.Intersect(new Double3(0.5, 1, 0), down, 0.25, 0, 1, out hit));
        Assert.Equal(0.0, hit.U);
        Assert.Equal(1.0 / 3.0, hit.V, 15); // (0.5 − 0.25)/(1 − 0.25)
        Assert.True(Annulus.Intersect(new Double3(0, 1, 0.5), down, 0.25, 0, 1, out hit));
        Assert.Equal(0.25, hit.U, 15); // φ = π/2

        Assert.True(Annulus.Intersect(new Double3(1, 1, 0), down, 0.25, 0, 1, out hit)); // outer edge is included
        Assert.Equal(1.0, hit.V, 15);
        Assert.True(Annulus.Intersect(new Double3(0.25, 1, 0), down, 0.25, 0, 1, out _)); // inner edge is included
        Assert.False(Annulus.Intersect(new Double3(1 + 1e-12, 1, 0), down, 0.25, 0, 1, out _));
        Assert.False(Annulus.Intersect(new Double3(0.5, 1, 0), new Double3(1, 0, 0), 0.25, 0, 1, out _)); // parallel
    }

    [Fact]
    public void RandomSegmentsAgreeWithSignChangeOracle()
    {
        var rng = new Random(99);
        int compared = 0, planeHits = 0, ringHits = 0;
        for (int i = 0; i < 2000; i++)
        {
            var o = new Double3(1.2 * (2 * rng.NextDouble() - 1), 2 * (2 * rng.NextDouble() - 1), 1.2 * (2 * rng.NextDouble() - 1));
            var d = new Double3(1.2 * (2 * rng.NextDouble() - 1), 4 * (2 * rng.NextDouble() - 1), 1.2 * (2 * rng.NextDouble() - 1));
            double tMin = rng.Next(2) == 0 ? 0 : 0.2 * rng.NextDouble(), tMax = 0.8 + 0.2 * rng.NextDouble();
            double ri = rng.Next(3) == 0 ? 0 : 0.9 * rng.NextDouble();
            double G(double t) => o.Y + d.Y * t;

            double g0 = G(tMin), g1 = G(tMax);
            if (Math.Min(Math.Abs(g0), Math.Abs(g1)) < 1e-9) continue; // ends within rounding of the plane
            bool crosses = (g0 < 0) != (g1 < 0);
            double tOracle = crosses ? ImplicitOracle.Bisect(G, tMin, tMax) : double.NaN;

            bool gotPlane = GroundPlane.Intersect(o, d, tMin, tMax, out PrimitiveHit ph);
            Assert.Equal(crosses, gotPlane);
            compared++;
            if (crosses)
            {
                planeHits++;
                // |d.y| ≥ ~1e-3 in practice; bisection and the closed form agree to ~1e-15/|d.y|.
                Assert.True(Math.Abs(ph.T - tOracle) < 1e-10);
                Assert.Equal(o.X + d.X * ph.T, ph.U, 12);
                Assert.Equal(o.Z + d.Z * ph.T, ph.V, 12);
            }

            bool gotRing = Annulus.Intersect(o, d, ri, tMin, tMax, out PrimitiveHit ah);
            if (!crosses) { Assert.False(gotRing); continue; }
            Double3 p = o + d * tOracle;
            double r = Math.Sqrt(p.X * p.X + p.Z * p.Z);
            if (Math.Abs(r - 1) < 1e-9 || Math.Abs(r - ri) < 1e-9) continue; // on an edge: undecidable
            bool inRing = r <= 1 && r >= ri;
            Assert.Equal(inRing, gotRing);
            if (!gotRing) continue;
            ringHits++;
            Assert.Equal(ph.T, ah.T);
            Assert.Equal(Double3.UnitY, ah.LocalNormal);
            Assert.Equal((r - ri) / (1 - ri), ah.V, 9);
            Assert.True(Annulus.LocalBounds.Expanded(1e-12).Contains(new Double3(p.X, 0, p.Z)));
        }
        Assert.True(compared > 1900 && planeHits > 500 && ringHits > 200, $"{compared} {planeHits} {ringHits}");
    }
}
