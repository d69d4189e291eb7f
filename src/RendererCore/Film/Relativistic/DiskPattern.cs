using System;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Film.Relativistic;

/// <summary>
/// The thin disk's azimuthal emission pattern, fixed in the frame that corotates with its Keplerian matter: a ray that
/// met the disk at azimuth φ, orbital radius r and chart time t_emit sees the pattern at corotating phase
/// ψ = φ − Ω(r)·t_emit, so each feature moves with the matter at its radius. t_emit = t_obs + Δt_ray, where t_obs is the
/// observer time (<see cref="AccretionDiskDesc.Time"/>) and Δt_ray the crossing's coordinate time less the launch's
/// (negative for camera rays, which are traced back in time: minus the light travel time). The factor scales the
/// emitted intensity and keeps each radius's colour (docs/RELATIVITY.md, Disk patterns).
/// </summary>
public readonly struct DiskPattern
{
    private readonly DiskPatternKind _kind;
    private readonly int _count;
    private readonly double _contrast, _windingPerLogRadius, _innerRadius, _spotRadius, _inverseTwoWidthSquared, _observerTime;

    public DiskPattern(AccretionDiskDesc disk)
    {
        _kind = disk.Pattern;
        _count = Math.Max(1, disk.PatternCount);
        _contrast = disk.PatternContrast;
        // A logarithmic spiral of pitch p: φ = cot(p)·ln(r/r_in) along an arm.
        _windingPerLogRadius = disk.PatternPitch >= 90 ? 0 : 1 / Math.Tan(disk.PatternPitch * Math.PI / 180);
        _innerRadius = Math.Max(disk.InnerRadius, 1e-12);
        _spotRadius = 0.5 * (disk.InnerRadius + disk.OuterRadius);
        _inverseTwoWidthSquared = 1 / (2 * disk.PatternWidth * disk.PatternWidth);
        _observerTime = disk.Time;
    }

    /// <summary>False for <see cref="DiskPatternKind.None"/>: the disk is shaded as without a pattern, bit for bit.</summary>
    public bool Enabled => _kind != DiskPatternKind.None;

    /// <summary>Corotating phase ψ = φ − Ω·(t_obs + Δt_ray) of a crossing (radians, not reduced).</summary>
    public double Phase(double azimuth, double angularVelocity, double rayTime) => azimuth - angularVelocity * (_observerTime + rayTime);

    /// <summary>Emissivity factor (≥ 0; mean 1 over ψ for spirals) at orbital radius r and corotating phase ψ.</summary>
    public double Emissivity(double radius, double phase)
    {
        switch (_kind)
        {
            case DiskPatternKind.Spiral:
                return 1 + _contrast * Math.Cos(_count * (phase - _windingPerLogRadius * Math.Log(Math.Max(radius, 1e-12) / _innerRadius)));
            case DiskPatternKind.Spots:
                double sum = 0, rs = _spotRadius;
                for (int k = 0; k < _count; k++)
                {
                    // Squared distance in the disk plane to spot k at (r_s, 2πk/m) (law of cosines).
                    double d2 = radius * radius + rs * rs - 2 * radius * rs * Math.Cos(phase - 2 * Math.PI * k / _count);
                    sum += Math.Exp(-d2 * _inverseTwoWidthSquared);
                }
                return 1 + _contrast * sum;
            default:
                return 1;
        }
    }
}
