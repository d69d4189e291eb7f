using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>The spherical-to-Cartesian map used by the (t, r, θ, φ) charts.</summary>
public static class SphericalEmbedding
{
    /// <summary>radius·(sinθ cosφ, sinθ sinφ, cosθ).</summary>
    public static Double3 ToCartesian(double radius, double theta, double phi)
    {
        ScalarMath.SinCos(theta, out double st, out double ct);
        ScalarMath.SinCos(phi, out double sp, out double cp);
        return new Double3(radius * st * cp, radius * st * sp, radius * ct);
    }

    /// <summary>Bounds of the identity radial map R(r) = r over r ∈ [lo, hi] (see <see cref="IMetricField.SceneRadiusBounds"/>).</summary>
    public static void RadiusBounds(double lo, double hi, out double radius, out double slope, out double bend)
    {
        radius = Math.Max(Math.Abs(lo), Math.Abs(hi));
        slope = 1;
        bend = 0;
    }
}
