using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Tests.TestSupport;

/// <summary>
/// Closed-form rays of Maxwell's fish-eye n = n₀/(1 + (r/R)²) about a centre O: each ray is a circle in the plane
/// through O, the start point P and the start direction, and every ray from P passes through the conjugate point
/// P' = O − R²(P − O)/|P − O|² (Maxwell 1854). The circle tangent to the direction at P through P' is therefore
/// the ray; its arc-length parameterisation is the oracle.
/// </summary>
public readonly struct FishEyeCircle
{
    public readonly Double3 Center;
    public readonly double Radius;
    /// <summary>Unit normal of the circle's plane.</summary>
    public readonly Double3 Normal;
    private readonly Double3 _start, _toCenter, _direction;

    public FishEyeCircle(Double3 lensCenter, double profileRadius, Double3 start, Double3 direction)
    {
        Double3 d = direction.Normalized();
        Double3 p = start - lensCenter;
        Double3 conjugate = Conjugate(lensCenter, profileRadius, start);
        var n = Double3.Cross(p, d);
        if (n.Length() < 1e-9 * p.Length()) throw new ArgumentException("A radial ray is a straight line, not a circle.");
        Normal = n.Normalized();
        Double3 m = Double3.Cross(Normal, d).Normalized();
        Double3 chord = conjugate - start;
        // |P' − (P + ρm)| = ρ  ⇒  ρ = |P' − P|² / (2 m·(P' − P)); flip m if that comes out negative.
        double rho = chord.LengthSquared() / (2 * Double3.Dot(m, chord));
        if (rho < 0) { m = -m; rho = -rho; }
        Radius = rho;
        Center = start + m * rho;
        _start = start; _toCenter = m; _direction = d;
    }

    /// <summary>P' = O − R²(P − O)/|P − O|².</summary>
    public static Double3 Conjugate(Double3 lensCenter, double profileRadius, Double3 p)
    {
        Double3 v = p - lensCenter;
        return lensCenter - v * (profileRadius * profileRadius / v.LengthSquared());
    }

    /// <summary>Point at arc length <paramref name="s"/> from the start.</summary>
    public Double3 Position(double s)
    {
        double a = s / Radius;
        return Center + (-_toCenter * Math.Cos(a) + _direction * Math.Sin(a)) * Radius;
    }

    /// <summary>Euclidean distance from <paramref name="x"/> to the circle.</summary>
    public double DistanceTo(Double3 x)
    {
        Double3 v = x - Center;
        double h = Double3.Dot(v, Normal);
        double inPlane = (v - Normal * h).Length();
        return Math.Sqrt(h * h + (inPlane - Radius) * (inPlane - Radius));
    }

    /// <summary>Arc length from the start, in the direction of travel, to the point of the circle nearest <paramref name="x"/>.</summary>
    public double ArcLengthTo(Double3 x)
    {
        Double3 u0 = _start - Center, u1 = x - Center;
        Double3 axis = Double3.Cross(u0, _direction).Normalized(); // the sense of travel
        double phi = Math.Atan2(Double3.Dot(Double3.Cross(u0, u1), axis), Double3.Dot(u0, u1));
        if (phi < 0) phi += 2 * Math.PI;
        return phi * Radius;
    }

    /// <summary>Largest distance of the circle from <paramref name="point"/>.</summary>
    public double FarthestFrom(Double3 point) => (Center - point).Length() + Radius;
}
