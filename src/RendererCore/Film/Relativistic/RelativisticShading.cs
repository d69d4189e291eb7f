using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Film.Relativistic;

/// <summary>
/// Observed radiance of the thin disk and the celestial sphere given the frequency ratio g = ν_obs/ν_emit.
/// Since I_ν/ν³ is invariant along a ray, a blackbody at T is observed as a blackbody at g·T (exact, colour
/// and intensity together); an arbitrary emitted colour is scaled by g⁴ (bolometric I/ν⁴, no hue shift).
/// The sky is a static emitter at infinity: its radiance is scaled by g⁴ with g = ν_obs/ν_∞.
/// With redshift off, emitted colours are shown unchanged.
/// </summary>
public sealed class RelativisticShading
{
    private readonly AccretionDiskDesc _disk;
    private readonly bool _redshift;
    private readonly double _scale;

    public RelativisticShading(AccretionDiskDesc? disk, bool redshift)
    {
        _disk = disk ?? new AccretionDiskDesc(); _redshift = redshift;
        double y = BlackbodyColor.Luminance(_disk.Temperature);
        _scale = y > 0 ? _disk.Intensity / y : 0;
    }

    /// <summary>Emitted temperature at orbital radius r: T_in (r/r_in)^(−3/4).</summary>
    public double Temperature(double radius) =>
        _disk.Temperature * Math.Pow(Math.Max(radius, 1e-12) / Math.Max(_disk.InnerRadius, 1e-12), -0.75);

    /// <summary>Observed radiance of the disk at orbital radius r seen with frequency ratio g (NaN g: black).</summary>
    public Double3 Radiance(double radius, double g)
    {
        if (_redshift && !(g > 0)) return default;
        double shift = _redshift ? g : 1;
        if (_disk.Coloring == DiskColoring.Blackbody) return BlackbodyColor.Radiance(Temperature(radius) * shift) * _scale;
        double t = Math.Clamp((radius - _disk.InnerRadius) / (_disk.OuterRadius - _disk.InnerRadius), 0, 1);
        double g2 = shift * shift;
        return Double3.Lerp(_disk.InnerColor, _disk.OuterColor, t) * (_disk.Intensity * g2 * g2);
    }

    /// <summary>Sky radiance scaled for the frequency ratio to infinity.</summary>
    public Double3 Sky(Double3 emitted, double g)
    {
        if (!_redshift || !(g > 0)) return emitted;
        double g2 = g * g;
        return emitted * (g2 * g2);
    }
}
