using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Tests.TestSupport;

/// <summary>
/// Seeded random fields whose index is continuous everywhere (f(1) = 0 at the support edge, Luneburg's n = 1 at
/// its rim), under random rotations, non-uniform scales and translations.
/// </summary>
public static class RandomFields
{
    public static double Uniform(Random rng, double lo, double hi) => lo + (hi - lo) * rng.NextDouble();

    public static Double3 InBall(Random rng, double radius)
    {
        while (true)
        {
            var v = new Double3(Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1));
            if (v.LengthSquared() <= 1) return v * radius;
        }
    }

    public static Double3 UnitVector(Random rng)
    {
        while (true)
        {
            Double3 v = InBall(rng, 1);
            double l = v.Length();
            if (l > 0.1) return v / l;
        }
    }

    public static Affine3 Transform(Random rng, double translation = 1, double minScale = 0.5, double maxScale = 2) =>
        Affine3.FromTrs(InBall(rng, translation),
            new Double3(Uniform(rng, -180, 180), Uniform(rng, -180, 180), Uniform(rng, -180, 180)),
            new Double3(Uniform(rng, minScale, maxScale), Uniform(rng, minScale, maxScale), Uniform(rng, minScale, maxScale)));

    /// <summary>A continuous random field (sphere or box; Exponential, Polynomial, Power or Luneburg profile).</summary>
    public static FieldSourceDesc Continuous(Random rng, string path, double spread = 1, double minSize = 0.6, double maxSize = 1.5)
    {
        FieldShapeType shape = rng.Next(2) == 0 ? FieldShapeType.SphereRadial : FieldShapeType.BoxVolume;
        double rOuter = Uniform(rng, minSize, maxSize);
        Affine3 xf = Transform(rng, spread);
        int kind = rng.Next(4);
        if (kind == 3)
            return new FieldSourceDesc { Path = path, Shape = FieldShapeType.SphereRadial, Curve = FieldCurveType.Luneburg, ROuter = rOuter, WorldFromLocal = xf };
        double amplitude = Uniform(rng, 0.05, 0.4) * (rng.Next(3) == 0 ? -1 : 1);
        double rInner = rng.Next(2) == 0 ? 0 : Uniform(rng, 0, 0.5) * rOuter;
        double a, b, c;
        FieldCurveType curve;
        switch (kind)
        {
            case 0: // a·exp(−b·u) + c with c = −a·e^(−b): f(1) = 0, f(0) = a(1 − e^(−b)) ≤ 1.
                curve = FieldCurveType.Exponential; a = 1; b = Uniform(rng, 0.5, 4); c = -Math.Exp(-b); break;
            case 1: // a + b·u + c·u² with a + b + c = 0, |f| ≤ ~1 on [0, 1].
                curve = FieldCurveType.Polynomial; a = Uniform(rng, 0.3, 1); c = Uniform(rng, -0.8, 0.8); b = -a - c; break;
            default: // a·(1 − u)^b + c with c = 0 and b > 1 (finite gradient at the edge).
                curve = FieldCurveType.Power; a = 1; b = Uniform(rng, 1.5, 3); c = 0; break;
        }
        return new FieldSourceDesc
        {
            Path = path, Shape = shape, Curve = curve, A = a, B = b, C = c, Amplitude = amplitude,
            RInner = rInner, ROuter = rOuter, WorldFromLocal = xf,
        };
    }

    public static FieldSourceDesc[] Scene(Random rng, int count, double spread = 1, double minSize = 0.6, double maxSize = 1.5)
    {
        var list = new List<FieldSourceDesc>();
        for (int i = 0; i < count; i++) list.Add(Continuous(rng, $"f{i}", spread, minSize, maxSize));
        return list.ToArray();
    }
}
