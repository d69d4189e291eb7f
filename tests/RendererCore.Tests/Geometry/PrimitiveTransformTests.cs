using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry.Primitives;
using XPrimeRay.RendererCore.Scene;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Geometry;

/// <summary>World-space use of the local primitives through an entity's affine maps.</summary>
public class PrimitiveTransformTests
{
    private static Affine3 RandomTransform(Random rng, bool mirror)
    {
        var scale = new Double3(0.3 + 2 * rng.NextDouble(), 0.3 + 2 * rng.NextDouble(), 0.3 + 2 * rng.NextDouble());
        if (mirror) scale = new Double3(-scale.X, scale.Y, scale.Z);
        var rot = new Double3(360 * rng.NextDouble(), 360 * rng.NextDouble(), 360 * rng.NextDouble());
        var t = new Double3(4 * rng.NextDouble() - 2, 4 * rng.NextDouble() - 2, 4 * rng.NextDouble() - 2);
        return Affine3.FromTrs(t, rot, scale);
    }

    private static Double3 RandomUnit(Random rng) =>
        new Double3(rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5).Normalized();

    [Fact]
    public void EllipsoidHitsAndInverseTransposeNormalsMatchTheWorldGradient()
    {
        var rng = new Random(31);
        int hits = 0;
        for (int i = 0; i < 300; i++)
        {
            Affine3 worldFromLocal = RandomTransform(rng, mirror: i % 3 == 0);
            Affine3 localFromWorld = worldFromLocal.Inverse();
            // World implicit function of the ellipsoid: G(x) = |L(x)|² − 1.
            double G(Double3 x) { Double3 l = localFromWorld.TransformPoint(x); return Double3.Dot(l, l) - 1; }

            Double3 a = worldFromLocal.T + RandomUnit(rng) * 8;
            Double3 b = worldFromLocal.T + RandomUnit(rng) * 0.5; // aim near the centre so most rays hit
            Double3 o = localFromWorld.TransformPoint(a), d = localFromWorld.TransformVector(b - a);
            if (!UnitSphere.Intersect(o, d, 0, 1, out PrimitiveHit hit)) continue;
            hits++;

            Double3 p = a + (b - a) * hit.T; // the shared parameter gives the world point directly
            // 1e-9: G has unit scale on the surface; T carries ~1e-15 relative error times stretch ≤ ~10.
            Assert.True(Math.Abs(G(p)) < 1e-9);

            Double3 n = PrimitiveNormals.LocalToWorld(localFromWorld, hit.LocalNormal);
            const double h = 1e-5;
            var grad = new Double3(
                G(p + new Double3(h, 0, 0)) - G(p - new Double3(h, 0, 0)),
                G(p + new Double3(0, h, 0)) - G(p - new Double3(0, h, 0)),
                G(p + new Double3(0, 0, h)) - G(p - new Double3(0, 0, h)));
            // G is quadratic, so central differences are exact up to rounding (~ε·|G|/h ≈ 1e-11).
            Assert.True((n - grad.Normalized()).Length() < 1e-6, $"case {i}");
            Assert.Equal(1.0, n.Length(), 12);
            Assert.True(Double3.Dot(n, p - worldFromLocal.T) > 0); // outward, mirrored maps included

            Assert.True(LocalPrimitive.WorldBounds(PrimitiveKind.Sphere, worldFromLocal).Expanded(1e-9).Contains(p));
        }
        Assert.True(hits > 200, $"{hits}");
    }

    [Fact]
    public void LeavingAHitPointWithTheSuggestedTMinDoesNotReHitTheSurface()
    {
        // The real self-intersection path: a world hit point is rounded, carried back to local space and
        // used as the next segment's start. Outward segments must see nothing; inward ones the far side.
        var rng = new Random(57);
        int cases = 0;
        foreach (PrimitiveKind kind in new[] { PrimitiveKind.Sphere, PrimitiveKind.Box, PrimitiveKind.Plane, PrimitiveKind.Disk })
        {
            for (int i = 0; i < 300; i++)
            {
                Affine3 w = RandomTransform(rng, mirror: i % 4 == 0), l = w.Inverse();
                Double3 a = w.T + RandomUnit(rng) * 6, b = w.T + RandomUnit(rng) * 0.2;
                Double3 o = l.TransformPoint(a), d = l.TransformVector(b - a);
                if (!LocalPrimitive.Intersect(kind, 0.1, o, d, 0, 1, out PrimitiveHit hit)) continue;
                Double3 p = a + (b - a) * hit.T;
                Double3 n = PrimitiveNormals.LocalToWorld(l, hit.LocalNormal);
                Double3 side = Double3.Dot(n, b - a) < 0 ? n : -n; // the side the ray came from

                Double3 lo = l.TransformPoint(p);
                Double3 away = l.TransformVector(side * 3);
                Assert.False(LocalPrimitive.Intersect(kind, 0.1, lo, away, PrimitiveEpsilon.SelfIntersectionTMin(lo, away), 1, out _));

                if (kind is PrimitiveKind.Sphere or PrimitiveKind.Box)
                {
                    Double3 into = l.TransformVector(-side * 20);
                    Assert.True(LocalPrimitive.Intersect(kind, 0.1, lo, into, PrimitiveEpsilon.SelfIntersectionTMin(lo, into), 1, out PrimitiveHit far));
                    Assert.True(far.T * into.Length() > 1e-3, $"{kind} case {i}: re-hit at t = {far.T}"); // a real chord, not the start
                }
                cases++;
            }
        }
        Assert.True(cases > 600, $"{cases}");
    }

    [Fact]
    public void PlaneWorldBoundsStayInfiniteUnderRotation()
    {
        var w = Affine3.FromTrs(new Double3(1, 2, 3), new Double3(30, 0, 0), Double3.One);
        Aabb3 b = LocalPrimitive.WorldBounds(PrimitiveKind.Plane, w);
        Assert.Equal(Aabb3.Infinite.Min, b.Min);
        Assert.Equal(Aabb3.Infinite.Max, b.Max);
        Assert.Equal(UnitBox.LocalBounds.Max, LocalPrimitive.LocalBounds(PrimitiveKind.Box).Max);
    }

    [Fact]
    public void DispatchMatchesDirectCalls()
    {
        var o = new Double3(0.2, 1.5, -0.1);
        var d = new Double3(0.1, -3, 0.2);
        Assert.True(LocalPrimitive.Intersect(PrimitiveKind.Sphere, 0, o, d, 0, 1, out PrimitiveHit s));
        UnitSphere.Intersect(o, d, 0, 1, out PrimitiveHit s2);
        Assert.Equal(s2.T, s.T);
        Assert.True(LocalPrimitive.Intersect(PrimitiveKind.Box, 0, o, d, 0, 1, out PrimitiveHit bx));
        UnitBox.Intersect(o, d, 0, 1, out PrimitiveHit bx2);
        Assert.Equal(bx2.T, bx.T);
        Assert.True(LocalPrimitive.Intersect(PrimitiveKind.Plane, 0, o, d, 0, 1, out PrimitiveHit pl));
        Assert.Equal(0.5, pl.T);
        Assert.True(LocalPrimitive.Intersect(PrimitiveKind.Disk, 0.05, o, d, 0, 1, out PrimitiveHit dk));
        Assert.Equal(0.5, dk.T);
        Assert.False(LocalPrimitive.Intersect(PrimitiveKind.Disk, 0.9, o, d, 0, 1, out _));
    }
}
