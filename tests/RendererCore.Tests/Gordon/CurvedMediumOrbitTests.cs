using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.Relativity;
using XPrimeRay.RendererCore.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>
/// A spherically symmetric medium at rest around a Schwarzschild hole (M = 1), traced as null geodesics of
/// <see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/> in the Kerr–Schild chart and compared with the optical
/// (Fermat) geometry of ĝ.
/// </summary>
/// <remarks>
/// Derivation (the oracle). In Schwarzschild coordinates g = −A dt² + B dr² + r²dΩ², A = 1 − 2M/r, B = 1/A. The
/// static medium has u = ξ_t/√A, u_t = −√A, so ĝ_tt = −A + (1 − 1/n²)A = −A/n² and the spatial part is unchanged:
/// ĝ = −(A/n²)dt² + B dr² + r²dΩ². Null rays are the geodesics of the optical metric dt² = (n²/A)(B dr² + r²dΩ²).
/// With E = (A/n²) dt/dλ and L = r² dφ/dλ (b = L/E), the null condition gives B (dr/dλ)² = (n²/A)E² − L²/r², so with
/// u = 1/r the orbit equation is (du/dφ)² = F(u) = n²/b² − u² + 2Mu³ (= (Au²/b²)(h − b²) with h = n²r²/A).
/// Circular null orbits need F = F′ = 0, i.e. b² = h and dh/dr = 0: the photon sphere moves to the minimum of
/// n(r)²r²/A(r), and the critical impact parameter is b_c = n r/√A there. The Kerr–Schild chart differs from
/// Schwarzschild's only in t (x, y, z are r, θ, φ in Cartesian form), and E, L are the same Killing components, so
/// the traced azimuth, periapsis and capture are directly comparable.
/// The profile n = 1 + κ(r − 2M)²/r³ = 1 + κu(1 − 2Mu)², κ = 5 (a scene Expression field), is ≥ 1, tends to 1 at
/// the horizon (so ĝ stays regular there and captured rays fall in as in vacuum) and pulls the photon sphere from
/// 3M in to ≈ 2.655M, with b_c ≈ 5.958 instead of √27 ≈ 5.196.
/// </remarks>
public class CurvedMediumOrbitTests
{
    private const double M = 1, Kappa = 5, SupportRadius = 400, StartDistance = 200;
    private readonly ITestOutputHelper _out;
    public CurvedMediumOrbitTests(ITestOutputHelper output) { _out = output; }

    private static double Index(double u) => 1 + Kappa * u * (1 - 2 * M * u) * (1 - 2 * M * u);

    /// <summary>d ln h/dr for h = n²r³/(r − 2M): 2n′/n + 3/r − 1/(r − 2M), with n′ = κ(r − 2M)(6M − r)/r⁴.</summary>
    private static double LogSlope(double r)
    {
        double n = Index(1 / r), dn = Kappa * (r - 2 * M) * (6 * M - r) / (r * r * r * r);
        return 2 * dn / n + 3 / r - 1 / (r - 2 * M);
    }

    private static double PhotonSphere()
    {
        double lo = 2.1 * M, hi = 3 * M; // slope < 0 at 2.1M, > 0 at 3M (checked in the test)
        for (int i = 0; i < 200; i++) { double mid = 0.5 * (lo + hi); if (LogSlope(mid) < 0) lo = mid; else hi = mid; }
        return 0.5 * (lo + hi);
    }

    private static double CriticalImpactParameter(double r) => Index(1 / r) * r / Math.Sqrt(1 - 2 * M / r);

    private static CurvedGordonMetric<KerrSchildMetric, FieldSystem, CurvedMedium> Metric()
    {
        SceneSnapshot snapshot = TransportHarness.Snapshot(new FieldSourceDesc
        {
            Path = "fields/halo", Shape = FieldShapeType.SphereRadial, Curve = FieldCurveType.Expression,
            Expression = $"1 + {Kappa}*(r - {2 * M})^2 / r^3", ROuter = SupportRadius,
        });
        // Built directly: the set-up check refuses this support box, which holds the hole (CurvedGordonValidationTests).
        return CurvedGordonMedia.Exact(KerrSchildMetric.Schwarzschild(M), snapshot, MediumVelocityField.AtRest, Affine3.Identity);
    }

    private static double Radius(in RayState4 s) => Math.Sqrt(s.X[1] * s.X[1] + s.X[2] * s.X[2] + s.X[3] * s.X[3]);

    private readonly record struct Trace(bool Captured, double Sweep, double Periapsis, double ImpactParameter, double StartRadius, int Steps);

    /// <summary>
    /// A ray launched along +x at (−200, y, 0) with L/E = b, integrated (DOPRI5, 1e-11) until it is back at its start
    /// radius moving out, or inside 1.01·2M. Periapsis: where x·k changes sign, located on the dense output.
    /// </summary>
    private static Trace TraceRay(double b)
    {
        var metric = Metric();
        RayState4 start = SchwarzschildDeflectionTests.StartWithImpactParameter(metric, StartDistance, b);
        double bStart = Math.Abs(FirstIntegrals.Of(metric, start).ImpactParameter);
        double rs = Radius(in start);
        double sweep = 0, last = Math.Atan2(start.X[2], start.X[1]), periapsis = double.NaN;
        bool captured = false, inbound = true;
        RayState4 previous = start;
        GeodesicTestKit.Integrate(metric, start, 1e-11,
            s =>
            {
                if (metric.IsInsideHorizon(in s.X, 0.01)) { captured = true; return true; }
                double outward = s.X[1] * s.K[1] + s.X[2] * s.K[2] + s.X[3] * s.K[3];
                return outward > 0 && Radius(in s) >= rs;
            },
            out int steps,
            s =>
            {
                double a = Math.Atan2(s.X[2], s.X[1]), d = a - last;
                if (d > Math.PI) d -= 2 * Math.PI;
                if (d < -Math.PI) d += 2 * Math.PI;
                sweep += d; last = a;
                double outward = s.X[1] * s.K[1] + s.X[2] * s.K[2] + s.X[3] * s.K[3];
                if (inbound && outward > 0)
                {
                    inbound = false;
                    periapsis = PeriapsisAfter(metric, previous);
                }
                previous = s;
            },
            s => captured ? 1 : Radius(in s) - rs);
        return new Trace(captured, Math.Abs(sweep), periapsis, bStart, rs, steps);
    }

    /// <summary>The radius where x·k turns positive after <paramref name="before"/>: re-integrated at 1e-13, located on the dense output.</summary>
    private static double PeriapsisAfter<TMetric>(TMetric metric, RayState4 before) where TMetric : struct, IMetricField
    {
        static double Outward(in RayState4 s) => s.X[1] * s.K[1] + s.X[2] * s.K[2] + s.X[3] * s.K[3];
        RayState4 at = GeodesicTestKit.Integrate(metric, before, 1e-13, s => Outward(in s) > 0, out _, null, s => Outward(in s));
        return Radius(in at);
    }

    /// <summary>F(u) = n²/b² − u² + 2Mu³.</summary>
    private static double OrbitFunction(double u, double b) { double n = Index(u); return n * n / (b * b) - u * u + 2 * M * u * u * u; }

    /// <summary>Turning point: the root of F between u_s (F &gt; 0) and the photon sphere (F &lt; 0 for an escaping ray).</summary>
    private static double TurningPoint(double b, double us, double uPhoton)
    {
        double lo = us, hi = uPhoton;
        for (int i = 0; i < 200; i++) { double mid = 0.5 * (lo + hi); if (OrbitFunction(mid, b) > 0) lo = mid; else hi = mid; }
        return 0.5 * (lo + hi);
    }

    /// <summary>
    /// Swept azimuth 2∫_{u_s}^{u0} du/√F. With u = u0 − s² and F(u0) = 0, F = s²G(s) where, exactly,
    /// G = −D(n + n₀)/b² + (u + u0) − 2M(u² + u·u0 + u0²) and D = (n − n₀)/(u − u0) = κ[1 − 4M(u + u0) + 4M²(u² + u·u0 + u0²)]
    /// (n is a cubic in u), so the integrand 2/√G is smooth up to the turning point, with no cancellation there.
    /// </summary>
    private static double QuadratureSweep(double b, double us, double u0)
    {
        double n0 = Index(u0);
        double Integrand(double s)
        {
            double u = u0 - s * s, q = u * u + u * u0 + u0 * u0;
            double d = Kappa * (1 - 4 * M * (u + u0) + 4 * M * M * q);
            double g = -d * (Index(u) + n0) / (b * b) + (u + u0) - 2 * M * q;
            return 2 / Math.Sqrt(g);
        }
        return 2 * GeodesicTestKit.Integrate(Integrand, 0, Math.Sqrt(u0 - us), 1e-14);
    }

    [Fact]
    public void ThePhotonSphereIsTheSingleMinimumOfTheOpticalPotential()
    {
        // The capture criterion below assumes h = n²r²/A falls from the horizon to one minimum and rises after it.
        double rPhoton = PhotonSphere();
        for (double r = 2.001 * M; r < SupportRadius; r *= 1.001)
            Assert.True(r < rPhoton ? LogSlope(r) < 0 : LogSlope(r) > 0 || r - rPhoton < 1e-9, $"d ln h/dr at r = {r}");
        _out.WriteLine($"photon sphere r = {rPhoton:R}, b_c = {CriticalImpactParameter(rPhoton):R} (vacuum: 3, {Math.Sqrt(27):R})");
        Assert.True(Math.Abs(rPhoton - 3 * M) > 0.3 * M, "the profile must move the photon sphere visibly");
    }

    [Theory]
    [InlineData(6.6)]
    [InlineData(8.0)]
    [InlineData(15.0)]
    [InlineData(40.0)]
    public void SweptAzimuthMatchesTheOpticalMetricsOrbitQuadrature(double b)
    {
        Trace t = TraceRay(b);
        Assert.False(t.Captured);
        double us = 1 / t.StartRadius, u0 = TurningPoint(t.ImpactParameter, us, 1 / PhotonSphere());
        double expected = QuadratureSweep(t.ImpactParameter, us, u0);
        double vacuum = SchwarzschildDeflectionTests.ExactSweep(t.ImpactParameter, t.StartRadius);
        double error = Math.Abs(t.Sweep - expected);
        _out.WriteLine($"b = {t.ImpactParameter:R}: swept {t.Sweep:R}, quadrature {expected:R} (vacuum {vacuum:R}), |error| {error:E2}, " +
                       $"periapsis {t.Periapsis:R} vs {1 / u0:R} ({Math.Abs(t.Periapsis - 1 / u0):E2}), {t.Steps} steps");
        // The medium's share of the bending is large (vs the vacuum sweep), so agreement tests ĝ, not just g.
        Assert.True(Math.Abs(expected - vacuum) > 1e-2, $"medium effect {expected - vacuum}");
        // DOPRI5 at 1e-11 over 200–460 steps from r = 200: measured 1.4e-12 (b = 40) to 2.2e-11 (b = 6.6, closest to
        // the photon sphere, where local errors are amplified); the bound is 20× the worst.
        Assert.True(error < 5e-10, $"|error| = {error:E3}");
        // Periapsis (dense output of a 1e-13 re-integration of the last inbound step) against the root of F:
        // measured ≤ 2.3e-11 M, bound 40×.
        Assert.True(Math.Abs(t.Periapsis - 1 / u0) < 1e-9, $"periapsis {t.Periapsis:R} vs {1 / u0:R}");
    }

    [Fact]
    public void RaysJustInsideTheShiftedCriticalImpactParameterAreCapturedJustOutsideEscape()
    {
        double rPhoton = PhotonSphere(), bc = CriticalImpactParameter(rPhoton);
        // ±0.01 % of b_c: 6e-4 in b, far above the launch's b error (1e-12) and the integration's, far below the shift.
        Trace inside = TraceRay(bc * (1 - 1e-4)), outside = TraceRay(bc * (1 + 1e-4));
        Assert.True(inside.Captured, $"b = {inside.ImpactParameter} should be captured (b_c = {bc})");
        Assert.False(outside.Captured, $"b = {outside.ImpactParameter} should escape (b_c = {bc})");
        // The escaping ray turns where h(r) = b², just outside the shifted photon sphere and well inside 3M.
        double u0 = TurningPoint(outside.ImpactParameter, 1 / outside.StartRadius, 1 / rPhoton);
        _out.WriteLine($"b_c = {bc:R} at r = {rPhoton:R}; escaping ray periapsis {outside.Periapsis:R} vs {1 / u0:R}, sweep {outside.Sweep:R}");
        // Measured 7e-11 M after ~1.2 extra turns near the unstable orbit (errors grow there); bound 1e-8.
        Assert.True(Math.Abs(outside.Periapsis - 1 / u0) < 1e-8, $"periapsis {outside.Periapsis} vs {1 / u0}");
        Assert.True(outside.Periapsis < 2.9 * M);
        // In vacuum b = 1.02·√27 escapes; in this medium it is captured (b < b_c).
        Assert.True(TraceRay(1.02 * Math.Sqrt(27)).Captured);
    }
}
