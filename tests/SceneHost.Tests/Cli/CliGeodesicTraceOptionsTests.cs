using System;
using System.Globalization;
using System.Text.Json;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>
/// <c>xprimeray trace --metric …</c> options beyond mass and spin (wormhole parameters, observer orbit, step cap,
/// projection, disk, integrator, escape and horizon limits), each against a closed form or an orbit quadrature.
/// Launches sit in the equatorial plane at (x, 0, 0), where the observer's frame is aligned with the scene axes: +x
/// is radial, +y is along ∂_φ, +z along −∂_θ, so a local direction (−cos ψ, s·sin ψ, 0) points inward at angle ψ.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class CliGeodesicTraceOptionsTests(ITestOutputHelper output)
{
    private static readonly CultureInfo Inv = CultureInfo.InvariantCulture;

    private static JsonElement Trace(params string[] args) => CliRunner.TraceJson(args);

    private static string N(double v) => v.ToString("R", Inv);
    private static string Dir(double x, double y, double z) => $"{N(x)},{N(y)},{N(z)}";
    private static double Get(JsonElement t, string name) => t.GetProperty(name).GetDouble();
    private static double Chart(JsonElement t, int i) => t.GetProperty("final_chart_coordinates")[i].GetDouble();

    /// <summary>
    /// The report echoes the metric settings it traced with, so it can be reproduced without the command line: the
    /// values given on the command line come back, and only the parameters the metric uses are listed.
    /// </summary>
    [Fact]
    public void ReportEchoesTheMetricSettingsUsed()
    {
        JsonElement kerr = Trace("--metric", "Kerr", "--mass", "2", "--spin", "1.5", "--from", "40,0,3", "--dir", "-1,0.1,0",
            "--escape-radius", "90", "--max-step-fraction", "0.3", "--project-every", "4", "--disk", "7,25",
            "--observer", "circular", "--orbit-radius", "30");
        JsonElement m = kerr.GetProperty("metric_settings");
        Assert.Equal(2, Get(m, "mass"));
        Assert.Equal(1.5, Get(m, "spin"));
        Assert.Equal(30, Get(m, "orbit_radius"));
        Assert.Equal(90, Get(m, "escape_radius"));
        Assert.Equal(0.3, Get(m, "max_step_fraction"));
        Assert.Equal(4, m.GetProperty("project_every").GetInt32());
        Assert.Equal(7, Get(m, "disk_inner_radius"));
        Assert.Equal(25, Get(m, "disk_outer_radius"));
        Assert.False(m.TryGetProperty("throat_radius", out _));

        JsonElement ellis = Trace("--metric", "Ellis", "--throat-radius", "2.5", "--from", "20,0,0", "--dir", "-1,0.2,0");
        JsonElement e = ellis.GetProperty("metric_settings");
        Assert.Equal(2.5, Get(e, "throat_radius"));
        Assert.False(e.TryGetProperty("spin", out _));
        Assert.False(e.TryGetProperty("orbit_radius", out _));
    }

    // ---- wormholes ---------------------------------------------------------------------------------------------

    /// <summary>
    /// Φ = 0 and a static observer: E = 1 and b = r₀ sin ψ, and the ray crosses iff b &lt; a (r(ℓ) ≥ a, equality only at
    /// the throat). Fixed b = 1.5: a = 1 turns it back, a = 2 lets it through. The swept azimuth (the chart φ, which is
    /// not wrapped) must match the quadrature. Measured errors: ≤ 6e-10 rad (DOPRI5 at tol 1e-10); 1e-7
    /// leaves a margin of 150 while a wrong throat radius (a = 1 vs 2 moves φ by 0.75 rad) or a missing r' term fails.
    /// </summary>
    [Theory]
    [InlineData(1.0, false)]
    [InlineData(2.0, true)]
    public void EllisThroatRadiusDecidesWhetherARayOfFixedImpactParameterCrosses(double a, bool crosses)
    {
        const double r0 = 10, sinPsi = 0.15, b = r0 * sinPsi;
        JsonElement t = Trace("--metric", "Ellis", "--throat-radius", N(a), "--from", "10,0,0",
            "--dir", Dir(-Math.Sqrt(1 - sinPsi * sinPsi), sinPsi, 0), "--tol", "1e-10");
        Assert.Equal("escaped", t.GetProperty("termination").GetString());
        // The physical photon runs opposite to the traced ray (−y, against ∂_φ): L < 0. Exact up to tetrad rounding.
        Assert.Equal(-b, Get(t, "impact_parameter"), 12);
        JsonElement chart = t.GetProperty("chart");
        Assert.Equal(crosses ? -1 : 1, chart.GetProperty("side").GetInt32());
        Assert.Equal(crosses ? "far" : "near", chart.GetProperty("side_name").GetString());
        double lf = Chart(t, 1), phi = Chart(t, 3);
        Assert.Equal(crosses, lf < 0);
        var q = WormholeOrbitQuadrature.Ellis(a);
        double rf = JsonVector.Get(t, "final_position").Length();
        Assert.True(rf >= 1000, $"stopped at r = {rf}, inside the default escape radius");
        double expected = crosses ? q.SweptThroughThroat(b, q.ProperLength(r0), lf) : q.SweptAroundThroat(b, r0, rf);
        output.WriteLine($"a = {a}: φ = {phi:R}, quadrature {expected:R}, Δ = {phi - expected:E2}, ℓ_f = {lf:R}");
        Assert.True(Math.Abs(phi - expected) < 1e-7, $"φ = {phi:R}, quadrature {expected:R}");
        // The scene position lies at that azimuth in its copy of ℝ³.
        Double3 p = JsonVector.Get(t, "final_position");
        Assert.Equal(0, Math.IEEERemainder(Math.Atan2(p.Y, p.X) - phi, 2 * Math.PI), 9);
    }

    /// <summary>
    /// A radial ray (b = 0) through the Interstellar wormhole: dℓ/dλ and dt/dλ are constant (all Christoffels it meets
    /// vanish), so the elapsed coordinate time is the proper length travelled, ℓ(r₀) + ℓ(r_f), and the throat cylinder
    /// of length 2a adds 2a to it. The motion is linear, so the integrator is exact up to rounding (measured ≤ 3e-12
    /// relative); 1e-9 relative still separates a = 0 from a = 3 (Δt = 6) by nine orders.
    /// </summary>
    [Theory]
    [InlineData(0.0)]
    [InlineData(3.0)]
    public void InterstellarHalfLengthAddsTwiceItsLengthToARadialCrossing(double halfLength)
    {
        JsonElement t = Trace("--metric", "Interstellar", "--rho", "1", "--half-length", N(halfLength), "--lensing-mass", "0.5",
            "--from", "10,0,0", "--dir", "-1,0,0", "--tol", "1e-10");
        Assert.Equal("escaped", t.GetProperty("termination").GetString());
        Assert.Equal(-1, t.GetProperty("chart").GetProperty("side").GetInt32());
        var q = WormholeOrbitQuadrature.Interstellar(1, halfLength, 0.5);
        double rf = JsonVector.Get(t, "final_position").Length();
        double expected = q.ProperLength(10) + q.ProperLength(rf);
        double elapsed = Math.Abs(Chart(t, 0));
        output.WriteLine($"a = {halfLength}: |Δt| = {elapsed:R}, ℓ(r₀) + ℓ(r_f) = {expected:R}");
        Assert.True(Math.Abs(elapsed - expected) < 1e-9 * expected, $"|Δt| = {elapsed:R}, expected {expected:R}");
        Assert.Equal(-q.ProperLength(rf), Chart(t, 1), 7);
    }

    /// <summary>
    /// --rho is the Interstellar throat radius (crossing iff b &lt; ρ) and --lensing-mass the width of the lensing region
    /// (a larger M bends more). b = 1.5 with ρ = 1 stays near, with ρ = 2 crosses; b = 3 with M = 0.5 and M = 2 both
    /// stay near with different deflections. Every case is compared with the quadrature (measured ≤ 5e-9 rad; bound 1e-7
    /// as for Ellis), and the two lensing masses differ by more than a thousand times the bound.
    /// </summary>
    [Theory]
    [InlineData(1.0, 0.5, 0.15, false)]
    [InlineData(2.0, 0.5, 0.15, true)]
    [InlineData(1.0, 0.5, 0.3, false)]
    [InlineData(1.0, 2.0, 0.3, false)]
    public void InterstellarRhoAndLensingMassShapeTheOrbit(double rho, double lensingMass, double sinPsi, bool crosses)
    {
        const double r0 = 10;
        double b = r0 * sinPsi;
        JsonElement t = Trace("--metric", "Interstellar", "--rho", N(rho), "--lensing-mass", N(lensingMass), "--from", "10,0,0",
            "--dir", Dir(-Math.Sqrt(1 - sinPsi * sinPsi), sinPsi, 0), "--tol", "1e-10");
        Assert.Equal(crosses ? "far" : "near", t.GetProperty("chart").GetProperty("side_name").GetString());
        var q = WormholeOrbitQuadrature.Interstellar(rho, 0, lensingMass);
        double rf = JsonVector.Get(t, "final_position").Length(), phi = Chart(t, 3);
        double expected = crosses ? q.SweptThroughThroat(b, q.ProperLength(r0), Chart(t, 1)) : q.SweptAroundThroat(b, r0, rf);
        output.WriteLine($"ρ = {rho}, M = {lensingMass}, b = {b}: φ = {phi:R}, quadrature {expected:R}, Δ = {phi - expected:E2}");
        Assert.True(Math.Abs(phi - expected) < 1e-7, $"φ = {phi:R}, quadrature {expected:R}");
        if (lensingMass == 2.0)
        {
            double weak = WormholeOrbitQuadrature.Interstellar(rho, 0, 0.5).SweptAroundThroat(b, r0, rf);
            Assert.True(phi - weak > 1e-4, $"M = 2 sweeps {phi:R}, M = 0.5 would sweep {weak:R}: the option had no effect");
        }
    }

    // ---- integrators, limits -----------------------------------------------------------------------------------

    /// <summary>
    /// Each geodesic integrator runs, says so, and reaches the quadrature's azimuth for the Ellis fly-by (a = 1, b = 1.5).
    /// RK4 is fixed-step (no error estimate, hence never a rejected step). Measured errors: RK4 at h = 0.05 2.9e-9,
    /// RKF45 1.6e-8 and DOPRI5 3.5e-10 at tol 1e-10. Bound 1e-7 (see the throat test).
    /// </summary>
    [Theory]
    [InlineData("RK4")]
    [InlineData("RKF45")]
    [InlineData("DOPRI5")]
    public void EveryGeodesicIntegratorRunsAndReportsItself(string integrator)
    {
        const double sinPsi = 0.15, b = 1.5;
        // RK4 has no tolerance (--tol is refused with it): its accuracy is its step, 0.05 (the radius cap
        // 0.3·max(r, 1) never shortens it); the adaptive methods start from 0.25.
        string[] accuracy = integrator == "RK4" ? ["--step", "0.05"] : ["--tol", "1e-10", "--step", "0.25"];
        JsonElement t = Trace(["--metric", "Ellis", "--from", "10,0,0", "--dir", Dir(-Math.Sqrt(1 - sinPsi * sinPsi), sinPsi, 0),
            "--integrator", integrator, .. accuracy, "--escape-radius", "200"]);
        Assert.Equal(integrator, t.GetProperty("integrator").GetString());
        Assert.Equal("escaped", t.GetProperty("termination").GetString());
        if (integrator == "RK4") Assert.Equal(0, t.GetProperty("rejected_steps").GetInt32());
        double rf = JsonVector.Get(t, "final_position").Length(), phi = Chart(t, 3);
        double expected = WormholeOrbitQuadrature.Ellis(1).SweptAroundThroat(b, 10, rf);
        output.WriteLine($"{integrator}: {t.GetProperty("steps").GetInt32()} steps, φ − quadrature = {phi - expected:E2}");
        Assert.True(Math.Abs(phi - expected) < 1e-7, $"φ = {phi:R}, quadrature {expected:R}");
    }

    /// <summary>
    /// An outgoing ray stops at the first step end beyond --escape-radius R; each step is capped at --max-step-fraction f
    /// of the radius, so it ends in [R, R(1 + f)]. The cap uses the previous step's scene speed, which in the far field
    /// changes by O(M/r) ≲ 2 % per step: allowed R(1 + 1.05 f). Measured overshoots 0.054 and 0.098 (f = 0.1), 0.0065
    /// and 0.0077 (f = 0.01).
    /// </summary>
    [Theory]
    [InlineData(100.0, 0.1)]
    [InlineData(300.0, 0.1)]
    [InlineData(100.0, 0.01)]
    [InlineData(300.0, 0.01)]
    public void EscapeRadiusAndStepFractionSetWhereTheRayStops(double escapeRadius, double fraction)
    {
        JsonElement t = Trace("--metric", "Schwarzschild", "--from", "50,0,0", "--dir", "1,0.3,0",
            "--escape-radius", N(escapeRadius), "--max-step-fraction", N(fraction));
        Assert.Equal("escaped", t.GetProperty("termination").GetString());
        double rf = JsonVector.Get(t, "final_position").Length();
        Assert.InRange(rf, escapeRadius, escapeRadius * (1 + 1.05 * fraction));
    }

    /// <summary>
    /// --project-every restores g(k, k) = 0: projecting every step leaves only one step's violation, never projecting
    /// lets it accumulate (RK4, h = 0.5, a b ≈ 6 fly-by: measured 2.0e-7 vs 8.4e-6, ×42). Required: at least ×5.
    /// </summary>
    [Fact]
    public void ProjectEveryStepKeepsTheNullViolationAtOneStepsError()
    {
        double Violation(string every) => Get(Trace("--metric", "Schwarzschild", "--from", "50,0,0", "--dir", "-1,0.12,0",
            "--integrator", "RK4", "--step", "0.5", "--project-every", every), "max_null_violation");
        double always = Violation("1"), never = Violation("0");
        output.WriteLine($"max |g(k,k)|/(k^t)²: every step {always:E2}, never {never:E2}");
        Assert.True(always * 5 < never, $"every step {always:E2}, never {never:E2}");
    }

    // ---- Kerr: horizon, observers, disk ------------------------------------------------------------------------

    /// <summary>
    /// Equatorial Kerr (a = 0.9 M) capture: a photon is captured iff its b lies between the retrograde and prograde
    /// circular-photon-orbit values b = −a ± 6M cos(⅓ arccos(∓a/M)). The launch b of a static observer at BL r₀ = 50 is
    /// b = g_tφ/(−g_tt) − s sin ψ β/√(−g_tt) with β = √(g_φφ + g_tφ²/(−g_tt)), inverted for ψ. Rays at 0.95 b_c are
    /// captured, at 1.05 b_c escape. Captured past-directed rays pile up outside the future horizon in the ingoing
    /// chart, so they stop in (r₊, r₊(1 + margin)].
    /// </summary>
    [Theory]
    [InlineData(-1, 0.95)]
    [InlineData(-1, 1.05)]
    [InlineData(1, 0.95)]
    [InlineData(1, 1.05)]
    public void KerrCaptureFollowsTheCircularPhotonOrbitImpactParameters(int s, double fraction)
    {
        const double m = 1, a = 0.9, r0 = 50;
        double bc = s < 0 ? -a + 6 * m * Math.Cos(Math.Acos(-a / m) / 3) : -a - 6 * m * Math.Cos(Math.Acos(a / m) / 3);
        // The same values from the photon-orbit radii, r = 2M(1 + cos(⅔ arccos(∓a/M))), b = ±3√(M r) − a:
        double rph = 2 * m * (1 + Math.Cos(2.0 / 3 * Math.Acos(s < 0 ? -a / m : a / m)));
        Assert.Equal(bc, s < 0 ? 3 * Math.Sqrt(m * rph) - a : -3 * Math.Sqrt(m * rph) - a, 12);
        double target = fraction * bc;
        double gtt = -(1 - 2 * m / r0), gtp = -2 * m * a / r0, gpp = r0 * r0 + a * a + 2 * m * a * a / r0;
        double beta = Math.Sqrt(gpp + gtp * gtp / -gtt);
        double sinPsi = (gtp / -gtt - target) * Math.Sqrt(-gtt) / (s * beta);
        Assert.InRange(sinPsi, 0, 1);
        JsonElement t = Trace("--metric", "Kerr", "--spin", N(a), "--from", $"{N(Math.Sqrt(r0 * r0 + a * a))},0,0",
            "--dir", Dir(-Math.Sqrt(1 - sinPsi * sinPsi), s * sinPsi, 0), "--tol", "1e-10", "--horizon-margin", "0.05");
        // The launch is exact up to tetrad rounding: 1e-9 relative (as in CliGeodesicTraceTests).
        Assert.True(Math.Abs(Get(t, "impact_parameter") - target) < 1e-9 * Math.Abs(target), $"b = {Get(t, "impact_parameter"):R}, wanted {target:R}");
        bool captured = fraction < 1;
        Assert.Equal(captured ? "horizon" : "escaped", t.GetProperty("termination").GetString());
        Assert.Equal(captured ? 4 : 0, t.GetProperty("termination_code").GetInt32());
        if (captured)
        {
            double rPlus = m + Math.Sqrt(m * m - a * a), r = BoyerLindquistRadius(JsonVector.Get(t, "final_position"), a);
            output.WriteLine($"b = {target:R}: stopped at r = {r:R} (r₊ = {rPlus:R})");
            Assert.InRange(r, rPlus, rPlus * 1.05);
        }
    }

    /// <summary>
    /// A ray launched straight inward (local −x) has k_phys = u + e_x with e_x ⊥ ξ_t, ξ_φ, so E = −g(u, ξ_t) and
    /// L = g(u, ξ_φ): b = (g_tφ + Ω g_φφ)/−(g_tt + Ω g_tφ) with the observer's Ω = 0 (static), −g_tφ/g_φφ (ZAMO, b = 0),
    /// or the Keplerian √M/(r_o^{3/2} + a√M) of --orbit-radius r_o (circular; 0 = the launch radius). Equatorial BL
    /// values at r = 10, a = 0.9 (the scene point is x = √(r² + a²)). Tetrad rounding: 1e-9 (absolute, |b| ≲ 4).
    /// </summary>
    [Theory]
    [InlineData("static", 0.0)]
    [InlineData("zamo", 0.0)]
    [InlineData("circular", 0.0)]
    [InlineData("circular", 20.0)]
    public void ObserverKindAndOrbitRadiusSetTheLaunchAngularMomentum(string observer, double orbitRadius)
    {
        const double m = 1, a = 0.9, r = 10;
        double gtt = -(1 - 2 * m / r), gtp = -2 * m * a / r, gpp = r * r + a * a + 2 * m * a * a / r;
        double omega = observer switch
        {
            "static" => 0,
            "zamo" => -gtp / gpp,
            _ => Math.Sqrt(m) / (Math.Pow(orbitRadius > 0 ? orbitRadius : r, 1.5) + a * Math.Sqrt(m)),
        };
        double norm = Math.Sqrt(-(gtt + 2 * omega * gtp + omega * omega * gpp));
        double energy = -(gtt + omega * gtp) / norm, b = (gtp + omega * gpp) / -(gtt + omega * gtp);
        string[] args = ["--metric", "Kerr", "--spin", N(a), "--from", $"{N(Math.Sqrt(r * r + a * a))},0,0", "--dir", "-1,0,0",
            "--tol", "1e-10", "--observer", observer];
        if (orbitRadius > 0) args = [.. args, "--orbit-radius", N(orbitRadius)];
        JsonElement t = Trace(args);
        Assert.Equal(observer, t.GetProperty("observer").GetString());
        output.WriteLine($"{observer} r_o = {orbitRadius}: b = {Get(t, "impact_parameter"):R} (expected {b:R})");
        Assert.Equal(b, Get(t, "impact_parameter"), 9);
        // "energy" is the final E, the launch value times (1 ± the reported relative drift; ~1e-6 for a ray that falls in).
        double drift = t.GetProperty("drift").GetProperty("energy").GetDouble();
        Assert.True(Math.Abs(Get(t, "energy") - energy) <= drift * energy + 1e-9, $"E = {Get(t, "energy"):R}, launch {energy:R}, drift {drift:E2}");
        // Launched inward from outside both photon orbits: captured iff b lies between their impact parameters.
        bool captured = b > -a - 6 * m * Math.Cos(Math.Acos(a / m) / 3) && b < -a + 6 * m * Math.Cos(Math.Acos(-a / m) / 3);
        Assert.Equal(captured ? "horizon" : "escaped", t.GetProperty("termination").GetString());
    }

    [Fact]
    public void StaticObserverIsRefusedInsideTheErgosphereWhereZamoWorks()
    {
        // BL r = 1.8 on the equator: inside the ergosphere (r < 2M) and outside r₊ = 1.436.
        string from = $"{N(Math.Sqrt(1.8 * 1.8 + 0.81))},0,0";
        CliResult r = CliRunner.Run("trace", "--metric", "Kerr", "--spin", "0.9", "--from", from, "--dir", "-1,0,0", "--json");
        Assert.True(r.ExitCode == 2, r.ToString());
        Assert.Contains("use the zamo observer", r.StdErr);
        Assert.Equal("", r.StdOut);
        Assert.Equal("zamo", Trace("--metric", "Kerr", "--spin", "0.9", "--from", from, "--dir", "-1,0,0", "--observer", "zamo")
            .GetProperty("observer").GetString());
    }

    /// <summary>
    /// An observer on the spin axis (R = 30) looking at the disk: on the axis ξ_φ = 0, so the photon has L = 0 and
    /// g = ν_obs/ν_em = 1/(√(−g_tt(R)) u^t(r)) with g_tt = −(1 − 2MR/(R² + a²)) on the axis and the prograde Keplerian
    /// u^t = (r^{3/2} + a√M)/(r^{3/4}√(r^{3/2} − 3M√r + 2a√M)), r the reported crossing radius. The crossing lies on
    /// z = 0 at that BL radius. Rounding and the 1e-10 tolerance: 1e-8. A disk that starts farther out is missed there.
    /// </summary>
    [Fact]
    public void DiskOptionPlacesTheDiskAndItsRedshiftMatchesTheAxisFormula()
    {
        const double m = 1, a = 0.9, R = 30;
        JsonElement t = Trace("--metric", "Kerr", "--spin", N(a), "--from", "0,0,30", "--dir", "0.3,0,-1", "--disk", "6,20", "--tol", "1e-10");
        Assert.Equal("hit", t.GetProperty("termination").GetString());
        Assert.True(t.GetProperty("hit_disk").GetBoolean());
        double r = Get(t, "disk_radius");
        Assert.InRange(r, 6, 20);
        Double3 p = JsonVector.Get(t, "final_position");
        Assert.True(Math.Abs(p.Z) < 1e-9, $"disk point off the plane: {p}");
        Assert.Equal(r, BoyerLindquistRadius(p, a), 9);
        double sr = Math.Sqrt(r), r32 = r * sr;
        double ut = (r32 + a * Math.Sqrt(m)) / (Math.Pow(r, 0.75) * Math.Sqrt(r32 - 3 * m * sr + 2 * a * Math.Sqrt(m)));
        double g = 1 / (Math.Sqrt(1 - 2 * m * R / (R * R + a * a)) * ut);
        output.WriteLine($"crossing r = {r:R}, g = {Get(t, "disk_frequency_ratio"):R}, formula {g:R}");
        Assert.Equal(g, Get(t, "disk_frequency_ratio"), 8);

        JsonElement miss = Trace("--metric", "Kerr", "--spin", N(a), "--from", "0,0,30", "--dir", "0.3,0,-1", "--disk", N(r + 2) + ",40", "--tol", "1e-10");
        Assert.True(!miss.GetProperty("hit_disk").GetBoolean() || Get(miss, "disk_radius") >= r + 2, "hit the disk inside its inner radius");
    }

    /// <summary>BL r of a Kerr–Schild point: (x² + y²)/(r² + a²) + z²/r² = 1.</summary>
    private static double BoyerLindquistRadius(Double3 p, double a)
    {
        double w = p.X * p.X + p.Y * p.Y + p.Z * p.Z - a * a;
        return Math.Sqrt(0.5 * (w + Math.Sqrt(w * w + 4 * a * a * p.Z * p.Z)));
    }

    // ---- bad values --------------------------------------------------------------------------------------------

    [Theory]
    [InlineData("--throat-radius must be greater than 0 (got -1)", "--metric", "Ellis", "--throat-radius", "-1")]
    [InlineData("--throat-radius must be greater than 0 (got 0)", "--metric", "Ellis", "--throat-radius", "0")]
    [InlineData("--rho must be greater than 0", "--metric", "Interstellar", "--rho", "0")]
    [InlineData("--half-length must not be negative", "--metric", "Interstellar", "--half-length", "-0.5")]
    [InlineData("--lensing-mass must be greater than 0", "--metric", "Interstellar", "--lensing-mass", "-1")]
    [InlineData("--spin 1.2 exceeds the mass 1", "--metric", "Kerr", "--spin", "1.2")]
    [InlineData("--spin -3 exceeds the mass 2", "--metric", "KerrBL", "--mass", "2", "--spin", "-3")]
    [InlineData("--mass must be greater than 0", "--metric", "Kerr", "--mass", "0")]
    [InlineData("--metric: 'Wormhole' is not one of Minkowski, Schwarzschild, Kerr", "--metric", "Wormhole")]
    [InlineData("--throat-radius applies only to Ellis metrics, not to Kerr", "--metric", "Kerr", "--throat-radius", "2")]
    [InlineData("--rho applies only to Interstellar metrics, not to Ellis", "--metric", "Ellis", "--rho", "2")]
    [InlineData("--spin applies only to Kerr and KerrBL metrics, not to Schwarzschild; remove it, or change the metric type; Schwarzschild takes: --mass, --integrator", "--metric", "Schwarzschild", "--spin", "0.5")]
    [InlineData("--orbit-radius applies only when --observer is circular, not static; remove it, or set --observer to circular", "--metric", "Kerr", "--orbit-radius", "12")]
    [InlineData("--orbit-radius must not be negative", "--metric", "Kerr", "--observer", "circular", "--orbit-radius", "-1")]
    [InlineData("--max-step-fraction must be greater than 0", "--metric", "Kerr", "--max-step-fraction", "0")]
    [InlineData("--project-every must not be negative", "--metric", "Kerr", "--project-every", "-1")]
    [InlineData("--project-every: '1.5' is not a whole number", "--metric", "Kerr", "--project-every", "1.5")]
    [InlineData("--disk OUTER (6) must exceed --disk INNER (20)", "--metric", "Kerr", "--disk", "20,6")]
    [InlineData("--disk: '6' is not INNER,OUTER", "--metric", "Kerr", "--disk", "6")]
    [InlineData("--horizon-margin must not be negative", "--metric", "Kerr", "--horizon-margin", "-0.1")]
    [InlineData("--horizon-margin applies only to Schwarzschild, Kerr, KerrBL and Expression metrics, not to Ellis", "--metric", "Ellis", "--horizon-margin", "0.1")]
    [InlineData("--disk INNER must not be negative (got -1)", "--metric", "Kerr", "--disk", "-1,20")]
    [InlineData("--tol must be at least 1E-14 (got -1)", "--metric", "Kerr", "--tol", "-1")]
    [InlineData("--max-steps must be at least 1 (got 0)", "--metric", "Kerr", "--max-steps", "0")]
    [InlineData("--observer: 'orbiting' is not one of static, zamo, circular", "--metric", "Kerr", "--observer", "orbiting")]
    [InlineData("--components must be 10 formulas, not 2", "--metric", "Expression", "--components", "-1; 1")]
    [InlineData("--components has a formula '1 + * x' that does not parse", "--metric", "Expression", "--components", "-1;0;0;0;1 + * x;0;0;1;0;1")]
    [InlineData("--horizon-radius applies only to Expression metrics, not to Kerr", "--metric", "Kerr", "--horizon-radius", "2")]
    [InlineData("--integrator Euler does not integrate geodesics", "--metric", "Kerr", "--integrator", "Euler")]
    [InlineData("--metric Expression needs its 10 formulas", "--metric", "Expression")]
    [InlineData("not outside its throat (radius 12); start farther out, or make --throat-radius smaller", "--metric", "Ellis", "--throat-radius", "12")]
    [InlineData("not outside its throat (radius 11)", "--metric", "Interstellar", "--rho", "11")]
    public void BadMetricValueExitsTwoNamingTheOption(string message, params string[] options)
    {
        CliResult r = CliRunner.Run(["trace", "--from", "10,0,0", "--dir", "-1,0,0", .. options, "--json"]);
        Assert.True(r.ExitCode == 2, r.ToString());
        Assert.Contains(message, r.StdErr);
        Assert.DoesNotContain("System.", r.StdErr);
        Assert.Equal("", r.StdOut.Trim());
    }

    [Fact]
    public void SphericalChartsRefuseALaunchOnTheAxis()
    {
        CliResult r = CliRunner.Run("trace", "--metric", "Ellis", "--from", "0,0,10", "--dir", "0,0,-1", "--json");
        Assert.True(r.ExitCode == 2, r.ToString());
        Assert.Contains("--from (0, 0, 10) lies on the z axis", r.StdErr);
    }

    [Theory]
    [InlineData("--throat-radius", "1")]
    [InlineData("--mass", "1")]
    [InlineData("--disk", "6,20")]
    public void MetricOptionWithoutAMetricIsAnError(string option, string value)
    {
        CliResult r = CliRunner.Run("trace", BundledScenes.Scene("luneburg"), "--from", "0,1,4", "--dir", "0,0,-1", option, value, "--json");
        Assert.True(r.ExitCode == 2, r.ToString());
        Assert.Contains($"{option} applies only to a traced geodesic; add --metric TYPE", r.StdErr);
    }

    [Fact]
    public void HelpListsTheMetricOptions()
    {
        CliResult r = CliRunner.Run("trace", "--help");
        Assert.Equal(0, r.ExitCode);
        foreach (string o in new[] { "--throat-radius", "--rho", "--half-length", "--lensing-mass", "--orbit-radius", "--max-step-fraction", "--project-every", "--disk" })
            Assert.Contains(o, r.StdOut);
    }

    /// <summary>
    /// Flat space: the local frame is the scene's, so the traced ray runs straight along --dir (regression: the frame's
    /// x axis was reversed, sending a −x ray towards +x in every metric). Straight-line rounding only: 1e-9.
    /// </summary>
    [Fact]
    public void MinkowskiTraceFollowsTheGivenDirection()
    {
        JsonElement t = Trace("--metric", "Minkowski", "--from", "10,1,-2", "--dir", "-2,0.5,1", "--escape-radius", "100");
        Double3 d = new Double3(-2, 0.5, 1).Normalized(), p = JsonVector.Get(t, "final_position") - new Double3(10, 1, -2);
        Assert.True((p - d * Double3.Dot(p, d)).Length() < 1e-9 * p.Length(), $"final position {p} is off the line {d}");
        Assert.True(Double3.Dot(p, d) > 0, "the ray went backwards");
        Assert.True((JsonVector.Get(t, "final_direction") - d).Length() < 1e-9, $"final direction {JsonVector.Get(t, "final_direction")}");
    }
}
