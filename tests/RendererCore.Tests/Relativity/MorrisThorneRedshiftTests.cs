using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// A Morris–Thorne wormhole with a non-zero redshift function (neither bundled profile has one):
/// r(ℓ) = √(ℓ² + ρ²), Φ(ℓ) = −m/√(ℓ² + ρ²) (ρ = 1, m = 0.5; Φ → 0 far away, e^Φ = e^{−1/2} at the throat, so
/// the throat is a gravitational well on both sides). Checks the metric's ∂g and Christoffels against finite differences
/// of g, and the gravitational redshift of photons between static observers against its closed form.
/// </summary>
public class MorrisThorneRedshiftTests
{
    private readonly ITestOutputHelper _out;
    public MorrisThorneRedshiftTests(ITestOutputHelper output) { _out = output; }

    /// <summary>The test profile (kept here: the library has no wormhole with Φ ≠ 0).</summary>
    private readonly struct WellProfile : IWormholeProfile
    {
        public readonly double Rho, Depth;
        public WellProfile(double rho, double depth) { Rho = rho; Depth = depth; }

        public double Radius(double l, out double drdl)
        {
            double r = Math.Sqrt(l * l + Rho * Rho);
            drdl = l / r;
            return r;
        }

        /// <summary>The Ellis radius function, so its bounds are the Ellis profile's.</summary>
        public void RadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
            new EllisProfile(Rho).RadiusBounds(lo, hi, out radius, out slope, out bend);

        public double Redshift(double l, out double dphidl)
        {
            double s = l * l + Rho * Rho;
            dphidl = Depth * l / (s * Math.Sqrt(s));
            return -Depth / Math.Sqrt(s);
        }
    }

    private const double Rho = 1, Depth = 0.5;
    private static readonly MorrisThorneMetric<WellProfile> Well = new(new WellProfile(Rho, Depth));

    /// <summary>Φ(ℓ) written again from the definition, so the oracles do not call the profile under test.</summary>
    private static double Phi(double l) => -Depth / Math.Sqrt(l * l + Rho * Rho);

    [Fact]
    public void DerivativesAndChristoffelsMatchFiniteDifferencesOfTheMetric()
    {
        var rng = new Random(11);
        double worstDg = 0, worstGamma = 0, worstAccel = 0;
        for (int i = 0; i < 24; i++)
        {
            // Both sides of the throat and the throat region itself, away from the chart's poles.
            var x = new Vector4d(rng.NextDouble(), 8 * rng.NextDouble() - 4, 0.2 + 2.7 * rng.NextDouble(), 6 * rng.NextDouble());
            Well.MetricDerivatives(in x, out Metric4 g, out Metric4 inv, out MetricDerivative4 dg);
            MetricDerivative4 fd = CentralDifference(in x);
            for (int a = 0; a < 4; a++)
                for (int p = 0; p < 10; p++)
                    worstDg = Math.Max(worstDg, Math.Abs(dg[a, p] - fd[a, p]) / (1 + Math.Abs(fd[a, p])));

            // Γ^μ_αβ = ½ g^μν(∂_α g_νβ + ∂_β g_να − ∂_ν g_αβ) from the finite differences, full index loops.
            Well.Christoffel(in x, out Christoffel4 gamma);
            var k = new Vector4d(1.7, -0.6, 0.3, 0.45);
            double[] accel = new double[4];
            for (int mu = 0; mu < 4; mu++)
                for (int a = 0; a < 4; a++)
                    for (int b = 0; b < 4; b++)
                    {
                        double reference = 0;
                        for (int nu = 0; nu < 4; nu++) reference += inv[mu, nu] * 0.5 * (fd[a, nu, b] + fd[b, nu, a] - fd[nu, a, b]);
                        worstGamma = Math.Max(worstGamma, Math.Abs(gamma[mu, a, b] - reference) / (1 + Math.Abs(reference)));
                        accel[mu] -= reference * k[a] * k[b];
                    }
            Vector4d direct = Well.GeodesicAcceleration(in x, in k);
            for (int mu = 0; mu < 4; mu++) worstAccel = Math.Max(worstAccel, Math.Abs(direct[mu] - accel[mu]) / (1 + Math.Abs(accel[mu])));
            // The redshift terms themselves, which nothing else in the suite exercises: Γ^t_tℓ = Φ′, Γ^ℓ_tt = Φ′e^{2Φ}.
            double l = x[1], dPhi = Depth * l / Math.Pow(l * l + Rho * Rho, 1.5);
            Assert.Equal(dPhi, gamma[0, 0, 1], 1e-14);
            Assert.Equal(dPhi * Math.Exp(2 * Phi(l)), gamma[1, 0, 0], 1e-14);
            Assert.Equal(-g[0, 0], Math.Exp(2 * Phi(x[1])), 1e-14);
        }
        _out.WriteLine($"worst relative error: ∂g {worstDg:E2}, Γ {worstGamma:E2}, −Γkk {worstAccel:E2}");
        // Central differences at h = 1e-5: truncation h²|g'''|/6 ≈ 1e-11 (all derivatives of g are O(1)–O(20) here) plus
        // rounding ε|g|/h ≈ 2e-16·17/1e-5 ≈ 3e-10 for the largest component g_φφ ≤ r² ≤ 17. Measured: ∂g 6.7e-11,
        // Γ 4.9e-11, −Γkk 3.1e-11. Bound 1e-8 is ≥ 100× that, while a wrong redshift term (e.g. Γ^t_tℓ = −Φ′ or a missing
        // e^{2Φ}) is off by ~|Φ′|, up to 0.19 here (≥ 1e-3 except within 0.01 of the throat).
        Assert.True(worstDg < 1e-8, $"∂g error {worstDg:E2}");
        Assert.True(worstGamma < 1e-8, $"Γ error {worstGamma:E2}");
        Assert.True(worstAccel < 1e-8, $"acceleration error {worstAccel:E2}");
    }

    /// <summary>Central differences of g (h = 1e-5), the shared metric-test oracle.</summary>
    private static MetricDerivative4 CentralDifference(in Vector4d x) => MetricTensorTests.FiniteDifference(Well, in x);

    /// <summary>
    /// Frequency of a photon between static observers. E = −p_t = e^{2Φ}k^t is conserved (∂_t is Killing) and a static
    /// observer has u = e^{−Φ}∂_t, so it measures ν = −g(k, u) = e^{−Φ}E: ν_obs/ν_em = e^{Φ(ℓ_em) − Φ(ℓ_obs)}, for any
    /// geodesic (radial or not). A radial ray also has dℓ/dt = e^{Φ} (from −e^{2Φ}dt² + dℓ² = 0), so the coordinate time
    /// it takes is Δt = ∫ e^{−Φ(ℓ)} dℓ, an oracle for the ℓ–t Christoffels (evaluated here by quadrature).
    /// </summary>
    [Theory]
    [InlineData(0.2, 20.0, 0.0)]    // climbing out of the well: redshift e^{Φ(0.2) − Φ(20)} ≈ 0.63
    [InlineData(6.0, -15.0, 0.0)]   // falling in, through the throat, and out on the other side
    [InlineData(-12.0, 3.0, 0.0)]   // from the far side to the near side
    [InlineData(8.0, -3.0, 1.2)]    // non-radial (b = 1.2 < e^{−Φ(0)}ρ = 1.65: still crosses); Δt has no 1-D oracle then
    public void StaticObserversSeeTheGravitationalRedshift(double lEmit, double lObserve, double b)
    {
        // Equatorial ray with E = 1, p_φ = b: k_ℓ² = e^{−2Φ} − b²/r² (null), pointed from ℓ_em toward ℓ_obs.
        var x = new Vector4d(0, lEmit, Math.PI / 2, 0);
        double r2 = lEmit * lEmit + Rho * Rho, sign = Math.Sign(lObserve - lEmit);
        Well.InverseMetric(in x, out Metric4 inv);
        var p = new Vector4d(-1, sign * Math.Sqrt(Math.Exp(-2 * Phi(lEmit)) - b * b / r2), 0, b);
        var start = new RayState4(in x, inv.Apply(in p));

        RayState4 end = GeodesicTestKit.Integrate(Well, start, 1e-11, s => sign * (s.X[1] - lObserve) >= 0, out int steps,
            eventValue: s => s.X[1] - lObserve);

        double ratio = StaticFrequency(in end) / StaticFrequency(in start);
        double expected = Math.Exp(Phi(lEmit) - Phi(lObserve));
        double dt = end.X[0] - start.X[0];
        double lo = Math.Min(lEmit, lObserve), hi = Math.Max(lEmit, lObserve);
        double expectedDt = GeodesicTestKit.Integrate(l => Math.Exp(-Phi(l)), lo, hi, 1e-13);
        _out.WriteLine($"ℓ {lEmit} → {lObserve}, b = {b}: ν ratio {ratio:R} vs {expected:R} (diff {Math.Abs(ratio - expected):E2}); " +
            (b == 0 ? $"Δt {dt:R} vs {expectedDt:R} (diff {Math.Abs(dt - expectedDt):E2}); " : "") + $"{steps} steps");

        // DOPRI5 at tol 1e-11 keeps E to ~1e-11 per step; ℓ_end is located on the dense output to ~1e-12 and enters through
        // Φ′ ≤ 0.4. Measured ratio errors 4.6e-12 … 1.9e-11. Bound 1e-9 (a sign error in Γ^t_tℓ gives e^{2ΔΦ} instead: off by ≥ 0.1).
        Assert.True(Math.Abs(ratio - expected) < 1e-9, $"ν ratio {ratio:R} vs {expected:R}");
        if (b == 0)
        {
            // Radial: Δt accumulates the per-step error over ≤ 35 units of t at tol 1e-11; measured 2.1e-12 … 2.4e-11. Bound 1e-8.
            Assert.True(Math.Abs(dt - expectedDt) < 1e-8, $"Δt {dt:R} vs {expectedDt:R}");
            Assert.True(Math.Abs(end.X[3]) < 1e-12, "a radial ray keeps its azimuth");
        }
        Well.ToScene(in end.X, out int side);
        Assert.Equal(lObserve < 0 ? -1 : 1, side);
    }

    /// <summary>−g(k, u) with u the library's static observer at the state's position.</summary>
    private static double StaticFrequency(in RayState4 s)
    {
        Well.Metric(in s.X, out Metric4 g);
        Vector4d u = ObserverTetrad.FourVelocity(in Well, in g, in s.X, ObserverKind.Static, 0);
        // The static observer is e^{−Φ}∂_t exactly (checked here so the ratio's oracle does not rest on it silently).
        Assert.Equal(Math.Exp(-Phi(s.X[1])), u[0], 1e-14);
        return -g.Dot(in s.K, in u);
    }
}
