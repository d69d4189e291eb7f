using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The horizon stop radius (<see cref="HorizonStop"/>): below it no photon can turn back out, at every spin up to a → M,
/// and a ray whose periapsis lies between the prograde photon orbit and the old relative margin now escapes.
/// </summary>
public class HorizonStopTests(ITestOutputHelper output)
{
    private const double M = 1;

    /// <summary>Kerr's radial potential R(r) = (r² + a² − aξ)² − Δ(η + (ξ − a)²) for E = 1, ξ = L_z/E, η = Q/E² (Carter 1968).</summary>
    private static double R(double a, double xi, double eta, double r) =>
        (r * r + a * a - a * xi) * (r * r + a * a - a * xi) - (r * r - 2 * M * r + a * a) * (eta + (xi - a) * (xi - a));

    [Theory]
    [InlineData(0.0)]
    [InlineData(0.5)]
    [InlineData(0.9)]
    [InlineData(0.99)]
    [InlineData(0.999)]
    [InlineData(0.9999)]
    public void NoPhotonTurnsBackBelowTheProgradePhotonOrbit(double a)
    {
        // Brute force over the constants of motion: a photon turns back out at a periapsis, a root of R where R goes from
        // negative (forbidden) to positive (allowed) outward. None may lie in (r₊, r_ph): then every ray that gets below the
        // stop radius (which lies in that interval) is captured, so stopping it there is exact. ξ ∈ [−20, 20], η ∈ [0, 60] on
        // a 401 × 241 grid, plus the vortical orbits (η < 0, |ξ| < a, η ≥ −(a − |ξ|)², which never reach the equator).
        double rp = M + Math.Sqrt(M * M - a * a), rph = HorizonStop.KerrProgradePhotonOrbit(M, a);
        double stop = HorizonStop.Radius(rp, rph, 0.01);
        Assert.True(stop > rp && stop < rph, $"stop radius {stop} outside (r₊, r_ph) = ({rp}, {rph})");
        int periapses = 0, checkedOrbits = 0;
        void Scan(double xi, double eta)
        {
            checkedOrbits++;
            const int n = 400;
            double prev = R(a, xi, eta, rp * (1 + 1e-12));
            for (int k = 1; k <= n; k++)
            {
                double v = R(a, xi, eta, rp + (rph - rp) * k / n);
                if (prev < 0 && v >= 0) periapses++;
                prev = v;
            }
        }
        for (int i = 0; i <= 400; i++)
            for (int j = 0; j <= 240; j++) Scan(-20 + 0.1 * i, 0.25 * j);
        for (int i = 0; i <= 40; i++)
        {
            double xi = a * (-1 + 2 * i / 40.0);
            for (int j = 1; j <= 10; j++) Scan(xi, -(a - Math.Abs(xi)) * (a - Math.Abs(xi)) * j / 10.0);
        }
        output.WriteLine($"a = {a}: r₊ {rp:F6}, r_ph {rph:F6}, stop {stop:F6}; {checkedOrbits} orbits, {periapses} periapses inside r_ph");
        Assert.Equal(0, periapses);
    }

    [Fact]
    public void BelowExtremeSpinTheStopRadiusIsTheRelativeMargin()
    {
        // Where the cap does not bind, the stop radius is r₊(1 + margin) bit for bit, so results there are unchanged.
        double rp = M + Math.Sqrt(M * M - 0.81);
        Assert.Equal(rp * 1.01, HorizonStop.Radius(rp, HorizonStop.KerrProgradePhotonOrbit(M, 0.9), 0.01));
        Assert.Equal(2 * 1.01, HorizonStop.Radius(2, 3, 0.01));
        Assert.Equal(3.0, HorizonStop.KerrProgradePhotonOrbit(M, 0), 14);
        // At a = 0.998 the relative margin (r₊·1.01 = 1.07385 M) already lies outside r_ph = 1.07332 M: the cap binds.
        double rp998 = M + Math.Sqrt(M * M - 0.998 * 0.998);
        Assert.True(HorizonStop.Radius(rp998, HorizonStop.KerrProgradePhotonOrbit(M, 0.998), 0.01) < rp998 * 1.01);
    }

    private struct MinRadiusSink<TMetric>(TMetric metric) : ISegmentSink where TMetric : struct, IMetricField
    {
        public double MinR = double.PositiveInfinity;
        public bool Accept(in RaySeg s)
        {
            MinR = Math.Min(MinR, metric.OrbitalRadius(new Vector4d(0, s.B.X, s.B.Y, s.B.Z)));
            return true;
        }
    }

    [Fact]
    public void ARayWithItsPeriapsisJustOutsideThePhotonOrbitEscapes()
    {
        // a = 0.999: r₊ = 1.04471, r_ph = 1.05208, and the relative margin alone stopped rays at r₊·1.01 = 1.05516. An
        // equatorial prograde photon with its periapsis at r_p = 1.054 (ξ from R(r_p) = 0, η = 0) lies in between: it must be
        // traced in, around and back out to the sky, in both Kerr charts the renderer uses.
        const double a = 0.999, rPeri = 1.054, rc = 6.03;
        double rp = M + Math.Sqrt(M * M - a * a);
        Assert.True(rPeri < rp * 1.01 && rPeri > HorizonStop.KerrProgradePhotonOrbit(M, a), "the test ray must lie in the band the old margin cut off");
        double dp = Math.Sqrt(rPeri * rPeri - 2 * M * rPeri + a * a);
        double xi = (rPeri * rPeri + a * a + a * dp) / (a + dp);
        Assert.True(Math.Abs(R(a, xi, 0, rPeri)) < 1e-12 && R(a, xi, 0, rPeri + 1e-4) > 0, "ξ must put a periapsis at r_p");

        // The ray at the camera event BL (r_c, π/2, 0): the photon's covariant p = (−1, p_r, 0, ξ) with p_r > 0 (it arrives moving
        // outward, from its periapsis) and g^μν p_μ p_ν = 0; the renderer traces it back, k = −p.
        var bl = new BoyerLindquistKerrMetric(M, a);
        var xBl = new Vector4d(0, rc, Math.PI / 2, 0);
        bl.InverseMetric(in xBl, out Metric4 inv);
        double rest = inv[0, 0] + 2 * inv[0, 3] * -xi + inv[3, 3] * xi * xi; // g^μν p_μ p_ν without the radial part, p_t = −1
        var p = new Vector4d(-1, Math.Sqrt(-rest / inv[1, 1]), 0, xi);
        Vector4d kBl = inv.Apply(in p) * -1.0;
        var map = new KerrChartMap(M, a);
        var settings = new GeodesicSettings(tolerance: 1e-10, initialStep: 0.5, maxSteps: 200_000, escapeRadius: 1000, projectEverySteps: 8);

        var cart = new CartesianBoyerLindquistKerrMetric(M, a);
        var cartStart = new RayState4(KerrChartMap.ToCartesian(in xBl), KerrChartMap.Apply(KerrChartMap.CartesianJacobian(in xBl), in kBl));
        var cartSink = new MinRadiusSink<CartesianBoyerLindquistKerrMetric>(cart);
        TerminationCode cartEnd = new GeodesicTransport<CartesianBoyerLindquistKerrMetric, DormandPrince5<RayState4>>(cart, settings)
            .Advance(in cartStart, ref cartSink).Transport.Termination;

        var ks = new KerrSchildMetric(M, a);
        var ksStart = new RayState4(map.ToKerrSchild(in xBl), KerrChartMap.Apply(map.KerrSchildJacobian(in xBl), in kBl));
        var ksSink = new MinRadiusSink<KerrSchildMetric>(ks);
        TerminationCode ksEnd = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(ks, settings)
            .Advance(in ksStart, ref ksSink).Transport.Termination;

        output.WriteLine($"ξ = {xi:R}: Cartesian BL {cartEnd}, closest r {cartSink.MinR:F6}; Kerr–Schild {ksEnd}, closest r {ksSink.MinR:F6}; "
            + $"photon orbit {ks.PhotonOrbitRadius:F6}, stop radius {HorizonStop.Radius(ks.HorizonRadius, ks.PhotonOrbitRadius, 0.01):F6}");
        Assert.Equal(TerminationCode.Escaped, cartEnd);
        Assert.Equal(TerminationCode.Escaped, ksEnd);
        // The segment ends sample the periapsis passage (the ray winds there, steps ≪ 0.1 M): within 1e-3 M above r_p.
        Assert.InRange(cartSink.MinR, rPeri - 1e-6, rPeri + 1e-3);
        Assert.InRange(ksSink.MinR, rPeri - 1e-6, rPeri + 1e-3);
    }
}
