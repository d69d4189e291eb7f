using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// A wormhole as an object: a profile, a mouth radius R (areal, chart units) beyond which each universe is treated as
/// Euclidean, and the placements of its two mouths. A ray travels straight in its universe and enters this chart only
/// inside a mouth's ball (world radius R·scale); leaving the ball it is mapped back through the static orthonormal frame
/// (exact for a profile that is flat at R, <see cref="CompactFlareProfile"/>; for asymptotically flat ones the cut-off
/// costs the deflection <see cref="ProfileCutoff.TailSweep{TProfile}"/>). Chart ↔ mouth frame: side = sign ℓ, local
/// position r(ℓ)(sinθ cosφ, sinθ sinφ, cosθ), as <see cref="MorrisThorneMetric{TProfile}.ToScene"/>.
/// </summary>
public readonly struct WormholeChart<TProfile> : IChartMap where TProfile : struct, IWormholeProfile
{
    public readonly MorrisThorneMetric<TProfile> Metric;
    public readonly double MouthRadius, MouthLength;
    public readonly MouthPlacement A, B;

    /// <param name="profile">r(ℓ) and Φ(ℓ) of the wormhole.</param>
    /// <param name="mouthRadius">R in chart units: at least the profile's flat radius where it has one; NaN picks it
    /// (<see cref="CompactFlareProfile.MouthRadius"/>), and is an error for the other profiles.</param>
    /// <param name="a">Mouth A (side +1, ℓ &gt; 0).</param>
    /// <param name="b">Mouth B (side −1, ℓ &lt; 0).</param>
    /// <exception cref="ArgumentException">R is not beyond the throat, or is inside a compact profile's support, or is missing for an asymptotically flat profile.</exception>
    public WormholeChart(TProfile profile, double mouthRadius, MouthPlacement a, MouthPlacement b)
    {
        double throat = profile.Radius(0, out _);
        if (profile is CompactFlareProfile compact)
        {
            if (double.IsNaN(mouthRadius)) mouthRadius = compact.MouthRadius;
            else if (!(mouthRadius >= compact.MouthRadius))
                throw new ArgumentException($"mouth radius {mouthRadius} is inside the flare (it ends at ρ + w/2 = {compact.MouthRadius}): use at least that, or omit it", nameof(mouthRadius));
        }
        else if (double.IsNaN(mouthRadius))
            throw new ArgumentException("this profile is only asymptotically flat: give its mouth radius (docs/RELATIVITY.md tabulates the deflection each radius costs)", nameof(mouthRadius));
        if (!(mouthRadius > throat) || !double.IsFinite(mouthRadius))
            throw new ArgumentException($"mouth radius {mouthRadius} must be a finite number beyond the throat radius {throat}", nameof(mouthRadius));
        Metric = new MorrisThorneMetric<TProfile>(profile);
        MouthRadius = mouthRadius;
        MouthLength = ProperLength(in profile, mouthRadius);
        A = a; B = b;
    }

    private WormholeChart(in WormholeChart<TProfile> chart, MouthPlacement a, MouthPlacement b)
    {
        Metric = chart.Metric; MouthRadius = chart.MouthRadius; MouthLength = chart.MouthLength; A = a; B = b;
    }

    public MouthPlacement Mouth(int side) => side < 0 ? B : A;

    /// <summary>
    /// This wormhole with both mouth frames turned so that a ray at world point <paramref name="world"/> (near the mouth on
    /// <paramref name="side"/>) moving along <paramref name="direction"/> lies in the chart's equator θ = π/2, at φ = 0: the
    /// spherical chart's poles, where sin θ = 0, are then a quarter turn from the ray's plane. (A radial ray's plane is any
    /// plane through it.)
    /// </summary>
    public WormholeChart<TProfile> TurnedFor(Double3 world, Double3 direction, int side)
    {
        MouthPlacement mouth = Mouth(side);
        Double3 p = mouth.PointToLocal(world), d = mouth.DirectionToLocal(direction);
        Double3 e1 = p.Normalized(), n = Double3.Cross(p, d);
        if (!(n.Length() > 1e-12 * p.Length()))
            n = Double3.Cross(e1, Math.Abs(e1.X) < 0.9 ? Double3.UnitX : Double3.UnitY);
        Double3 e3 = n.Normalized(), e2 = Double3.Cross(e3, e1);
        var turn = Affine3.FromColumns(e1, e2, e3, default);
        return new WormholeChart<TProfile>(in this, A.Turned(in turn), B.Turned(in turn));
    }

    /// <summary>World radius of the mouth's ball on <paramref name="side"/>.</summary>
    public double WorldRadius(int side) => MouthRadius * Mouth(side).Scale;

    public Vector4d WorldToChart(Double3 world, int side)
    {
        Double3 p = Mouth(side).PointToLocal(world);
        double r = p.Length();
        double theta = Math.Acos(Math.Clamp(p.Z / r, -1, 1)), phi = Math.Atan2(p.Y, p.X);
        return new Vector4d(0, (side < 0 ? -1 : 1) * ProperLength(in Metric.Profile, r), theta, phi);
    }

    public Double3 ChartToWorld(in Vector4d x, out int side)
    {
        Double3 local = Metric.ToScene(in x, out side);
        return Mouth(side).PointToWorld(local);
    }

    public bool IsThroatCrossing(in RayState4 from, in RayState4 to, out int side)
    {
        side = to.X[1] < 0 ? -1 : 1;
        return (from.X[1] < 0) != (to.X[1] < 0);
    }

    public RayState4 MapThroughThroat(in RayState4 state)
    {
        Vector4d x = state.X, k = state.K;
        return new RayState4(new Vector4d(x[0], -x[1], x[2], x[3]), new Vector4d(k[0], -k[1], k[2], k[3]), state.Lambda, state.ConstraintDrift);
    }

    /// <summary>
    /// The null momentum of a static observer's unit direction <paramref name="worldDirection"/> at chart point x:
    /// k^t = e^{−Φ}, spatial components the direction's along r̂, θ̂, φ̂ over √g (radial flipped on side −1, where outward is −ℓ).
    /// </summary>
    public Vector4d DirectionToChart(in Vector4d x, Double3 worldDirection)
    {
        int side = x[1] < 0 ? -1 : 1;
        Double3 d = Mouth(side).DirectionToLocal(worldDirection);
        Vector4d v = ChartMap.VectorFromScene(in Metric, in x, d);
        double phi = Metric.Profile.Redshift(x[1], out _);
        return new Vector4d(Math.Exp(-phi) * d.Length(), v[1], v[2], v[3]);
    }

    /// <summary>The unit world direction the static observer at x sees the momentum k move in (the inverse of <see cref="DirectionToChart"/>).</summary>
    public Double3 DirectionToWorld(in Vector4d x, in Vector4d k, out int side)
    {
        side = x[1] < 0 ? -1 : 1;
        double r = Metric.Profile.Radius(x[1], out _);
        (double st, double ct) = Math.SinCos(x[2]);
        (double sp, double cp) = Math.SinCos(x[3]);
        var rHat = new Double3(st * cp, st * sp, ct);
        var thetaHat = new Double3(ct * cp, ct * sp, -st);
        var phiHat = new Double3(-sp, cp, 0);
        Double3 local = rHat * (side * k[1]) + thetaHat * (r * k[2]) + phiHat * (r * st * k[3]);
        return Mouth(side).DirectionToWorld(local.Normalized());
    }

    /// <summary>ℓ ≥ 0 of areal radius r: closed form for the compact flare, bisection otherwise.</summary>
    private static double ProperLength(in TProfile profile, double r) =>
        profile is CompactFlareProfile compact ? compact.ProperLength(r) : ProfileCutoff.ProperLengthAt(in profile, r);
}
