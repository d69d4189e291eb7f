using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// One physical off-equatorial null ray of Kerr (M = 1, a = 0.9) traced in both charts, Boyer–Lindquist and Cartesian
/// Kerr–Schild, from the same event with the same momentum, mapped between the charts by the exact transformation.
/// </summary>
/// <remarks>
/// The transformation (ingoing Kerr–Schild, as <see cref="KerrSchildMetric"/> uses it; verified below by pulling g_KS
/// back to g_BL): T = t + τ(r), φ̃ = φ + ψ(r), x + iy = (r + ia) sinθ e^{iφ̃}, z = r cosθ, with Δ = r² − 2Mr + a² =
/// (r − r₊)(r − r₋), dτ/dr = 2Mr/Δ, dψ/dr = a/Δ, so by partial fractions
/// τ = 2M/(r₊ − r₋)·[r₊ ln(r − r₊) − r₋ ln(r − r₋)] (its constant is irrelevant) and
/// ψ = a/(r₊ − r₋)·ln((r − r₊)/(r − r₋)), the constant chosen so that ψ → 0 at infinity (ψ ≈ −a/r − aM/r²).
/// The KS point's scene azimuth is φ̃ + atan(a/r) = φ + ψ + atan(a/r): the two a/r terms cancel and the naive
/// scene-azimuth difference is ≈ −aM/r² (the polar angles differ at O(a²/r²) too), which the test also shows; the exact
/// comparison maps the KS end point back to (r, θ, φ) with φ = atan2(y, x) − atan2(a, r) − ψ(r).
/// Oracles: E, L_z and Carter's Q are chart-independent constants (the two charts' FirstIntegrals.OfKerr use different
/// formulas for p_θ); the end point (θ, φ), the affine parameter and BL time at a common end radius, and the asymptotic
/// direction there must agree between the two independent integrations.
/// </remarks>
public class ChartComparisonTests
{
    private readonly ITestOutputHelper _out;
    public ChartComparisonTests(ITestOutputHelper output) { _out = output; }

    private const double M = 1, A = 0.9, StartR = 30, EndR = 1000;
    private static readonly KerrSchildMetric Ks = new(M, A);
    private static readonly BoyerLindquistKerrMetric Bl = new(M, A);

    private static readonly KerrChartMap Map = new(M, A);
    private static double Tau(double r) => Map.Tau(r);
    private static double Psi(double r) => Map.Psi(r);
    private static Vector4d ToKerrSchild(in Vector4d b) => Map.ToKerrSchild(in b);
    private static double[,] Jacobian(in Vector4d b) => Map.KerrSchildJacobian(in b);
    private static Vector4d Apply(double[,] j, in Vector4d v) => KerrChartMap.Apply(j, in v);

    /// <summary>Ingoing null ray at the BL event (r, θ, 0) with E = 1, p_φ = lz, p_θ = pTheta.</summary>
    private static RayState4 BoyerLindquistStart(double theta, double lz, double pTheta)
    {
        var x = new Vector4d(0, StartR, theta, 0);
        Bl.InverseMetric(in x, out Metric4 inv);
        var p = new Vector4d(-1, 0, pTheta, lz);
        double rest = inv.Norm(in p);
        p[1] = -Math.Sqrt(-rest / inv[1, 1]);
        return new RayState4(in x, inv.Apply(in p));
    }

    [Fact]
    public void TransformationPullsTheKerrSchildMetricBackToBoyerLindquist()
    {
        // Guards the oracle map: J^T g_KS J = g_BL at off-equatorial points in and near the ergoregion and far out.
        foreach (var b in new[] { new Vector4d(0, 30, Math.PI / 3, 0.4), new Vector4d(0, 2.1, 1.2, 4.0), new Vector4d(0, 800, 2.6, -1.0) })
        {
            double[,] j = Jacobian(in b);
            Ks.Metric(ToKerrSchild(in b), out Metric4 gks);
            Bl.Metric(in b, out Metric4 gbl);
            Assert.Equal(b[1], Ks.RadiusAt(ToKerrSchild(in b)[1], ToKerrSchild(in b)[2], ToKerrSchild(in b)[3]), 1e-12 * b[1]);
            for (int m = 0; m < 4; m++)
                for (int n = 0; n < 4; n++)
                {
                    double pulled = 0;
                    for (int a = 0; a < 4; a++)
                        for (int c = 0; c < 4; c++) pulled += j[a, m] * gks[a, c] * j[c, n];
                    // Sixteen products per entry, each up to the natural scale √(|g_mm g_nn|) of the entry (r² far out,
                    // where off-diagonal entries cancel from ~r² to 0; 2Mr/Δ ≈ 4 at r = 2.1): rounding ~1e-15 of that scale
                    // (measured 1.8e-11 absolute = 5e-17 relative at r = 800). Bound 1e-12 relative to the scale.
                    double scale = Math.Sqrt((1 + Math.Abs(gbl[m, m])) * (1 + Math.Abs(gbl[n, n])));
                    Assert.True(Math.Abs(pulled - gbl[m, n]) < 1e-12 * scale,
                        $"at {b}: (J^T g_KS J)[{m},{n}] = {pulled:R} vs g_BL {gbl[m, n]:R}");
                }
        }
    }

    [Theory]
    [InlineData(4.0, 4.5)]    // prograde, Q ≈ 25.4: closest approach ≈ 5 M, strongly bent
    [InlineData(-3.0, -7.0)]  // retrograde, heading for the other hemisphere, Q ≈ 51.8
    public void OneRayInBothChartsHasTheSameConstantsAndEnd(double lz, double pTheta)
    {
        RayState4 bl0 = BoyerLindquistStart(Math.PI / 3, lz, pTheta);
        var ks0 = new RayState4(ToKerrSchild(in bl0.X), Apply(Jacobian(in bl0.X), in bl0.K));

        FirstIntegrals iBl = FirstIntegrals.OfKerr(in Bl, in bl0), iKs = FirstIntegrals.OfKerr(in Ks, in ks0);
        _out.WriteLine($"start: E {iBl.Energy:R}/{iKs.Energy:R}, Lz {iBl.AngularMomentumZ:R}/{iKs.AngularMomentumZ:R}, " +
            $"Q {iBl.Carter:R}/{iKs.Carter:R}, g(k,k)_KS {iKs.NullNorm:E2}");
        // The mapped momentum is the same covector: the constants agree to rounding (O(10) terms of size ≤ 60).
        Assert.Equal(iBl.Energy, iKs.Energy, 1e-12);
        Assert.Equal(iBl.AngularMomentumZ, iKs.AngularMomentumZ, 1e-12);
        Assert.Equal(iBl.Carter, iKs.Carter, 1e-10);
        Assert.True(Math.Abs(iKs.NullNorm) < 1e-12);
        Assert.True(Math.Abs(iBl.Carter) > 20, "the ray must be genuinely off-equatorial");

        const double tol = 1e-11;
        double rMin = double.PositiveInfinity;
        double blDrift = 0, ksDrift = 0;
        void Drift(FirstIntegrals i, ref double worst) => worst = Math.Max(worst, Math.Max(
            Math.Max(Math.Abs(i.Energy - iBl.Energy), Math.Abs(i.AngularMomentumZ - iBl.AngularMomentumZ)),
            Math.Abs(i.Carter - iBl.Carter) / iBl.Carter));
        RayState4 blEnd = GeodesicTestKit.Integrate(Bl, bl0, tol, s => s.K[1] > 0 && s.X[1] >= EndR, out int blSteps,
            s => { rMin = Math.Min(rMin, s.X[1]); Drift(FirstIntegrals.OfKerr(in Bl, in s), ref blDrift); },
            s => s.X[1] - EndR);
        double R(in RayState4 s) => Ks.RadiusAt(s.X[1], s.X[2], s.X[3]);
        RayState4 ksEnd = GeodesicTestKit.Integrate(Ks, ks0, tol,
            s => s.X[1] * s.K[1] + s.X[2] * s.K[2] + s.X[3] * s.K[3] > 0 && R(in s) >= EndR, out int ksSteps,
            s => Drift(FirstIntegrals.OfKerr(in Ks, in s), ref ksDrift), s => R(in s) - EndR);

        // KS end point in BL terms (exact inverse map) and the naive scene angles for comparison.
        double r = R(in ksEnd), x = ksEnd.X[1], y = ksEnd.X[2], z = ksEnd.X[3];
        double thetaKs = Math.Acos(z / r), phiKs = Math.Atan2(y, x) - Math.Atan2(A, r) - Psi(r);
        double dTheta = thetaKs - blEnd.X[2], dPhi = Math.IEEERemainder(phiKs - blEnd.X[3], 2 * Math.PI);
        double naiveTheta = Math.Acos(z / Math.Sqrt(x * x + y * y + z * z)) - blEnd.X[2];
        double naivePhi = Math.IEEERemainder(Math.Atan2(y, x) - blEnd.X[3], 2 * Math.PI);
        // Asymptotic direction: BL's final k mapped into KS, against KS's own final k (unit spatial parts).
        Vector4d kMapped = Apply(Jacobian(in blEnd.X), in blEnd.K);
        double dDirection = DirectionDifference(kMapped, ksEnd.K);
        double dLambda = ksEnd.Lambda - blEnd.Lambda, dTime = (ksEnd.X[0] - Tau(r)) - blEnd.X[0];
        _out.WriteLine($"L_z {lz}, p_θ {pTheta}: r_min {rMin:F3}, steps BL {blSteps} KS {ksSteps}; end θ {blEnd.X[2]:R}, φ {blEnd.X[3]:R}");
        _out.WriteLine($"  exact map: Δθ {dTheta:E2}, Δφ {dPhi:E2}, Δdirection {dDirection:E2}, Δλ {dLambda:E2}, Δt_BL {dTime:E2}");
        _out.WriteLine($"  naive scene angles: Δθ {naiveTheta:E2}, Δφ {naivePhi:E2} (aM/r² = {A * M / (EndR * EndR):E2})");
        _out.WriteLine($"  worst drift of E, L_z, Q/Q₀: BL {blDrift:E2}, KS {ksDrift:E2}");

        Assert.True(rMin < 8, $"the ray should pass close to the hole (r_min {rMin})");
        // DOPRI5 at tol 1e-11 (abs = rel) on the contravariant state. Kerr–Schild holds E, L_z, Q to 5.8e-11 / 2.8e-11
        // (measured, the two rays): bound 1e-9. In BL the worst drift is in L_z = g_φφ k^φ + g_tφ k^t (and Q through p_φ)
        // at the far end: k^φ ~ L/r² ≈ 4e-6 is held to the absolute 1e-11 while g_φφ ~ r² ≈ 1e6 amplifies it (measured
        // 1.0e-8 / 5.6e-9 including the dense-output end state; on the steps of the first ray 5.2e-9 in L_z at r ≈ 1000,
        // scaling with tol: 4.7e-8 at 1e-10, 5.6e-10 at 1e-12, while E drifts only 2.5e-12). That is the chart's
        // conditioning, not an error of the ray; bound 5e-8.
        Assert.True(ksDrift < 1e-9, $"KS constants drift {ksDrift:E2}");
        Assert.True(blDrift < 5e-8, $"BL constants drift {blDrift:E2}");
        // Two independent integrations at tol 1e-11 of the same ray (bent near r ≈ 5–6 M). Measured end-point differences
        // Δθ, Δφ ≤ 3.4e-11 and Δdirection ≤ 3.6e-11: bound 1e-9 (the KS-vs-BL equatorial sweeps of KerrGeodesicTests
        // measured up to 2.5e-10 at this tolerance). λ and t reach ~1e3 along the path; measured Δλ ≤ 8e-9, Δt ≤ 4.1e-9
        // (1e-11 relative): bound 1e-7.
        Assert.True(Math.Abs(dTheta) < 1e-9 && Math.Abs(dPhi) < 1e-9, $"end angles differ by Δθ {dTheta:E2}, Δφ {dPhi:E2}");
        Assert.True(dDirection < 1e-9, $"asymptotic directions differ by {dDirection:E2}");
        Assert.True(Math.Abs(dLambda) < 1e-7 && Math.Abs(dTime) < 1e-7, $"Δλ {dLambda:E2}, Δt {dTime:E2}");
        // Without the map, the charts' scene angles differ by the offsets of the remarks: Δφ = ψ + atan(a/r) ≈ −aM/r²
        // (−9.0e-7 at r = 1000; next order M/r ≈ 0.1 % of it) and, from tanθ_scene = tanθ √(1 + a²/r²),
        // Δθ ≈ (a²/2r²) sinθ cosθ. Measured to 0.1 % of each; bounds 1 % of aM/r² and 1e-9 (the integrations' 1e-11 and the
        // O(a⁴/r⁴) remainder are far below) — so the offsets the exact map removes are real and three orders larger than
        // the exact comparison's differences.
        double offset = A * M / (EndR * EndR), th = blEnd.X[2];
        Assert.True(Math.Abs(naivePhi + offset) < 0.01 * offset, $"naive scene Δφ {naivePhi:E3} vs −aM/r² = {-offset:E3}");
        double thetaOffset = A * A / (2 * EndR * EndR) * Math.Sin(th) * Math.Cos(th);
        Assert.True(Math.Abs(naiveTheta - thetaOffset) < 1e-9, $"naive scene Δθ {naiveTheta:E3} vs {thetaOffset:E3}");
    }

    private static double DirectionDifference(in Vector4d a, in Vector4d b)
    {
        double na = Math.Sqrt(a[1] * a[1] + a[2] * a[2] + a[3] * a[3]), nb = Math.Sqrt(b[1] * b[1] + b[2] * b[2] + b[3] * b[3]);
        double d = 0;
        for (int i = 1; i < 4; i++) d = Math.Max(d, Math.Abs(a[i] / na - b[i] / nb));
        return d;
    }
}
