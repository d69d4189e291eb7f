using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film.Relativistic;

/// <summary>
/// Observed radiance of the thin disk and the celestial sphere given the frequency ratio g = ν_obs/ν_emit.
/// Since I_ν/ν³ is invariant along a ray, a blackbody at T is observed as a blackbody at g·T (exact, colour
/// and intensity together); an arbitrary emitted colour is scaled by g⁴ (bolometric I/ν⁴, no hue shift).
/// The sky is a static emitter at infinity: its radiance is scaled by g⁴ with g = ν_obs/ν_∞.
/// With redshift off, emitted colours are shown unchanged. A disk pattern (<see cref="DiskPattern"/>) scales the
/// emitted intensity by its emissivity at the crossing's corotating phase.
/// </summary>
public sealed class RelativisticShading
{
    private readonly AccretionDiskDesc _disk;
    private readonly bool _redshift;
    private readonly double _scale;
    private readonly DiskPattern _pattern;
    private readonly MetricPlacement _placement;

    public RelativisticShading(AccretionDiskDesc? disk, bool redshift) : this(disk, redshift, Affine3.Identity) { }

    /// <summary>
    /// Shading of a disk whose metric sits in the scene at <paramref name="placement"/> (the metric's
    /// <see cref="MetricDesc.Placement"/>): a pattern's azimuth is measured in the metric's own frame.
    /// </summary>
    public RelativisticShading(AccretionDiskDesc? disk, bool redshift, Affine3 placement)
    {
        _disk = disk ?? new AccretionDiskDesc(); _redshift = redshift;
        double y = BlackbodyColor.Luminance(_disk.Temperature);
        _scale = y > 0 ? _disk.Intensity / y : 0;
        _pattern = new DiskPattern(_disk);
        _placement = _pattern.Enabled ? new MetricPlacement(placement) : default;
    }

    /// <summary>The disk's pattern (disabled: <see cref="DiskPatternKind.None"/>).</summary>
    public DiskPattern Pattern => _pattern;

    /// <summary>
    /// Observed radiance of a ray that ended on the disk (<see cref="TransportResult.HitDisk"/>): <see cref="Radiance"/>
    /// at its radius and g, times the pattern's emissivity at the crossing's azimuth (about the metric's axis, from its
    /// +x axis) and emission time.
    /// </summary>
    public Double3 DiskRadiance(in TransportResult r)
    {
        Double3 c = Radiance(r.DiskRadius, r.FrequencyRatio);
        if (!_pattern.Enabled) return c;
        Double3 p = _placement.PointToMetric(r.Final.Position);
        return c * _pattern.Emissivity(r.DiskRadius, _pattern.Phase(Math.Atan2(p.Y, p.X), r.DiskAngularVelocity, r.DiskTime));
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
