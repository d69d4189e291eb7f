using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The shadow of a Kerr hole (M = 1) seen by a distant static observer, through the tetrad camera and the film
/// transport, against Bardeen's critical curve of spherical photon orbits (Bardeen 1973; closed form here):
/// a = 0.9 edge-on and a = 0.998 at inclination 17°, the two cases of the Tier-2 issue.
/// </summary>
public class KerrShadowTests(ITestOutputHelper output)
{
    private const double D = 1000;

    /// <summary>ξ = L/E and η = Q/E² of the spherical photon orbit at Boyer–Lindquist radius r (M = 1).</summary>
    private static (double Xi, double Eta) Orbit(double a, double r)
    {
        double xi = -(r * r * r - 3 * r * r + a * a * r + a * a) / (a * (r - 1));
        double eta = r * r * r * (4 * a * a - r * (r - 3) * (r - 3)) / (a * a * (r - 1) * (r - 1));
        return (xi, eta);
    }

    /// <summary>Bardeen's β² = η + a² cos²θ₀ − ξ² cot²θ₀: the orbit at r is seen from inclination θ₀ where it is ≥ 0.</summary>
    private static double BetaSquared(double a, double inclination, double r)
    {
        var (xi, eta) = Orbit(a, r);
        double s = Math.Sin(inclination), c = Math.Cos(inclination);
        return eta + a * a * c * c - xi * xi * c * c / (s * s);
    }

    /// <summary>
    /// Radius of the critical curve at screen angle φ ∈ [0, π] from the +α axis, with α = −ξ/sin θ₀ and β = √β² (upper
    /// half). The photon-orbit radii run from the prograde r₁ to the retrograde r₂; the orbits seen from θ₀ are those
    /// with β² ≥ 0, an interval [r_a, r_b] whose ends (β = 0) image at φ = 0 and π. Bisection finds the ends, a fine scan
    /// brackets the orbit imaged at φ, and bisection refines it.
    /// </summary>
    private static double CriticalRadius(double a, double inclination, double phi)
    {
        double r1 = 2 * (1 + Math.Cos(2.0 / 3 * Math.Acos(-a))), r2 = 2 * (1 + Math.Cos(2.0 / 3 * Math.Acos(a)));
        const int N = 20000;
        int first = -1, last = -1;
        for (int i = 0; i <= N; i++)
            if (BetaSquared(a, inclination, r1 + (r2 - r1) * i / N) >= 0) { if (first < 0) first = i; last = i; }
        if (first < 0) throw new InvalidOperationException("no photon orbit is seen from this inclination");
        double Edge(int inside, int outside)
        {
            double rin = r1 + (r2 - r1) * inside / N, rout = r1 + (r2 - r1) * outside / N;
            if (outside < 0 || outside > N) return rin;
            for (int k = 0; k < 100; k++)
            {
                double mid = 0.5 * (rin + rout);
                if (BetaSquared(a, inclination, mid) >= 0) rin = mid; else rout = mid;
            }
            return rin;
        }
        double ra = Edge(first, first - 1), rb = Edge(last, last + 1);
        // β = 0 exactly at the interval's ends (bisected to rounding), so they image at exactly φ = 0 or π.
        (double Alpha, double Beta) Screen(double r) =>
            (-Orbit(a, r).Xi / Math.Sin(inclination), r == ra || r == rb ? 0 : Math.Sqrt(Math.Max(0, BetaSquared(a, inclination, r))));
        double Angle(double r) { var (al, be) = Screen(r); return Math.Atan2(be, al); }
        double prevR = ra, prev = Angle(ra);
        for (int i = 1; i <= N; i++)
        {
            double r = i == N ? rb : ra + (rb - ra) * i / N, angle = Angle(r);
            if ((angle - phi) * (prev - phi) <= 0)
            {
                double lo = prevR, hi = r;
                bool rising = angle > prev;
                for (int k = 0; k < 100; k++)
                {
                    double mid = 0.5 * (lo + hi);
                    if ((Angle(mid) < phi) == rising) lo = mid; else hi = mid;
                }
                var (al, be) = Screen(0.5 * (lo + hi));
                return Math.Sqrt(al * al + be * be);
            }
            prevR = r; prev = angle;
        }
        throw new InvalidOperationException($"no photon orbit images at φ = {phi}");
    }

    [Theory]
    [InlineData(0.9, 90.0, 0.0)]
    [InlineData(0.9, 90.0, 45.0)]
    [InlineData(0.9, 90.0, 90.0)]
    [InlineData(0.9, 90.0, 135.0)]
    [InlineData(0.9, 90.0, 180.0)]
    [InlineData(0.998, 17.0, 0.0)]
    [InlineData(0.998, 17.0, 45.0)]
    [InlineData(0.998, 17.0, 90.0)]
    [InlineData(0.998, 17.0, 135.0)]
    [InlineData(0.998, 17.0, 180.0)]
    public void CaptureBoundaryMatchesBardeensCurve(double spin, double inclinationDegrees, double phiDegrees)
    {
        double phi = phiDegrees * Math.PI / 180, inc = inclinationDegrees * Math.PI / 180;
        // Observer at inclination θ₀ from the spin axis in the x–z plane, looking at the hole; right = +y (the α
        // direction), up = the spin axis projected on the sky (β).
        double s = Math.Sin(inc), c = Math.Cos(inc);
        var launch = new TetradLaunch(ObserverKind.Static, 0, new Double3(D * s, 0, D * c), new Double3(0, 1, 0),
            new Double3(-c, 0, s), new Double3(-s, 0, -c));
        var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(new KerrSchildMetric(1, spin),
            new GeodesicSettings(tolerance: 1e-10, escapeRadius: 1.5 * D, maxSteps: 200_000), launch, default);
        // A static observer at D sees impact parameter b at angle ψ from the centre with sin ψ = b√(1 − 2/D)/D
        // (Schwarzschild far field; Kerr corrections are O(a/D²) ≈ 10⁻⁶ here).
        bool Captured(double b)
        {
            double psi = Math.Asin(b * Math.Sqrt(1 - 2 / D) / D);
            Double3 local = new(Math.Sin(psi) * Math.Cos(phi), Math.Sin(psi) * Math.Sin(phi), Math.Cos(psi));
            var sink = new Sink();
            TerminationCode code = t.Advance(new RayState3(launch.Origin, launch.ToWorld(local)), ref sink).Termination;
            Assert.True(code is TerminationCode.Horizon or TerminationCode.Escaped, $"b = {b}: {code}");
            return code == TerminationCode.Horizon;
        }
        double lo = 1.5, hi = 9;
        Assert.True(Captured(lo) && !Captured(hi));
        for (int i = 0; i < 16; i++)
        {
            double mid = 0.5 * (lo + hi);
            if (Captured(mid)) lo = mid; else hi = mid;
        }
        double measured = 0.5 * (lo + hi), expected = CriticalRadius(spin, inc, phi);
        // One pixel of a 512² film spanning ±8 M (a field that frames the whole shadow) is 16/512 = 0.031 M. The bisection
        // resolves 7.5/2¹⁶ ≈ 10⁻⁴ M; the far-field map b(ψ) is good to ~b·M/D ≈ 5·10⁻³ M.
        output.WriteLine($"a = {spin}, i = {inclinationDegrees}°, φ = {phiDegrees}°: boundary {measured:F5} M, Bardeen {expected:F5} M, difference {measured - expected:E2}");
        Assert.True(Math.Abs(measured - expected) < 16.0 / 512, $"φ = {phiDegrees}°: boundary {measured}, Bardeen {expected}");
    }

    private struct Sink : ISegmentSink
    {
        public readonly bool Accept(in RaySeg segment) => true;
    }
}
