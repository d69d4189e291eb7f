using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Animation;

/// <summary>
/// Positions in spherical coordinates about a centre with +z as the pole (the spin axis of the bundled Kerr scenes):
/// r, polar angle θ from +z, azimuth φ from +x towards +y. An orbit track interpolates (r, θ, φ) linearly, φ the
/// shorter way round, which is what an observer's orbital phase and radius mean for a camera circling a hole.
/// </summary>
public static class OrbitPath
{
    /// <summary>Why two keys cannot be joined by an orbit (null when they can): a key at the centre or on the pole has
    /// no azimuth, and keys half a turn apart have no shorter way round.</summary>
    public static string? Problem(Double3 a, Double3 b, Double3 center)
    {
        var (ra, ta, pa) = Spherical(a - center);
        var (rb, tb, pb) = Spherical(b - center);
        // 1e-12 relative: below it the azimuth is rounding noise of the coordinates, not a direction.
        if (ra <= 1e-12 * Math.Max(1, center.Length()) || rb <= 1e-12 * Math.Max(1, center.Length())) return "a key lies at the orbit's centre, where it has no direction";
        if (Math.Sin(ta) < 1e-12 || Math.Sin(tb) < 1e-12) return "a key lies on the orbit's polar axis (+z through the centre), where it has no azimuth";
        if (Math.Abs(Math.Abs(Wrap(pb - pa)) - Math.PI) < 1e-9) return "two consecutive keys lie half a turn apart in azimuth, so the orbit has no shorter way round";
        return null;
    }

    /// <summary>The position a fraction <paramref name="u"/> of the way from <paramref name="a"/> to <paramref name="b"/>.</summary>
    public static double[] Between(Double3 a, Double3 b, Double3 center, double u)
    {
        var (ra, ta, pa) = Spherical(a - center);
        var (rb, tb, pb) = Spherical(b - center);
        double r = ra + (rb - ra) * u, theta = ta + (tb - ta) * u, phi = pa + Wrap(pb - pa) * u;
        double s = Math.Sin(theta);
        return [center.X + r * s * Math.Cos(phi), center.Y + r * s * Math.Sin(phi), center.Z + r * Math.Cos(theta)];
    }

    /// <summary>(r, θ, φ) of <paramref name="v"/>.</summary>
    public static (double R, double Theta, double Phi) Spherical(Double3 v)
    {
        double r = v.Length();
        return (r, r > 0 ? Math.Acos(Math.Clamp(v.Z / r, -1, 1)) : 0, Math.Atan2(v.Y, v.X));
    }

    /// <summary>An angle difference wrapped into (−π, π].</summary>
    private static double Wrap(double d)
    {
        d = Math.IEEERemainder(d, 2 * Math.PI);
        return d <= -Math.PI ? d + 2 * Math.PI : d;
    }
}
