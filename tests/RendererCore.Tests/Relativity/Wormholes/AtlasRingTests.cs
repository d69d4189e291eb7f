using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity.Wormholes;

/// <summary>
/// The rings near the throat, as a camera sees them: for a camera at distance D from mouth A (on its local +x axis), the
/// image radius α (angle from the mouth's centre) of the critical curve and of the Einstein rings of the two axial
/// directions, on the far side (rays through the throat, leaving mouth B along ±x) and on the near side (rays turned back,
/// leaving A along ±x), found by bisection on rays of the atlas transport and compared with orbit quadrature.
/// </summary>
/// <remarks>
/// Oracle. Outside the support space is flat, so a camera ray at angle α has impact parameter b = D sin α. A ray launched
/// at azimuth 0 and leaving at azimuth Φ heads, far away, along (cos Φ, sin Φ) (the exit mouth's frame). From the camera
/// the swept azimuth is Φ∞(b) − asin(b/D), with Φ∞ from infinity to infinity: through the throat (b &lt; ρ)
/// <see cref="CompactFlareProfileTests.FastCrossingSweepToInfinity"/>; turned back (ρ &lt; b &lt; R_m)
/// 2[asin(b/R_m) + ∫ from the turning point ℓ_t (r(ℓ_t) = b) to a + w of b/(r√(r² − b²)) dℓ], the quadrature taken in
/// ℓ = ℓ_t + s², which removes the turning point's inverse square root. Ring k is where the swept azimuth is kπ; the
/// critical curve is b_c = ρ (the throat cylinder r = ρ is the least radius), α_c = asin(ρ/D).
/// </remarks>
public class AtlasRingTests
{
    private readonly ITestOutputHelper _out;
    public AtlasRingTests(ITestOutputHelper output) { _out = output; }

    private const double D = 8, Rho = CompactFlareProfileTests.Rho, A0 = CompactFlareProfileTests.HalfLength, W = CompactFlareProfileTests.Width;
    private const double MouthRadius = Rho + W / 2;
    private static readonly MouthPlacement A = new(0, Affine3.FromTrs(new Double3(3, -2, 1), new Double3(10, 20, 30), Double3.One), 2);
    private static readonly MouthPlacement B = new(1, Affine3.FromTrs(new Double3(-5, 4, 0), new Double3(-40, 0, 70), Double3.One), 0.5);
    private static readonly WormholeAtlasTransport<CompactFlareProfile, XPrimeRay.RendererCore.Integrators.DormandPrince5<XPrimeRay.RendererCore.Relativity.Geodesics.RayState4>> Transport =
        AtlasTestKit.Transport(AtlasTestKit.TwoUniverses(A, B));

    [Fact]
    public void CriticalCurveLiesAtTheThroatsImpactParameter()
    {
        double oracle = Math.Asin(Rho / D);
        // Bisection on "does the camera ray pass the throat?" (true below the curve).
        double lo = oracle - 1e-6, hi = oracle + 1e-6;
        Assert.True(Crosses(lo) && !Crosses(hi), "the critical curve lies within 1e-6 rad of asin(ρ/D)");
        // Down to 1e-8 rad: there |b − ρ| ~ 8e-8 and a ray winds ~300 times round the throat cylinder before it decides.
        while (hi - lo > 1e-8) { double mid = 0.5 * (lo + hi); if (Crosses(mid)) lo = mid; else hi = mid; }
        double error = Math.Abs(0.5 * (lo + hi) - oracle);
        _out.WriteLine($"critical curve α = {0.5 * (lo + hi):R}, asin(ρ/D) = {oracle:R}, diff {error:E2} rad");
        // The bracket's half width is the resolution; the cylinder's circular orbits are neutrally stable, so the
        // integrator (tol 1e-12) decides every ray of the bisection correctly and the error stays within it. Bound 1e-8 rad.
        Assert.True(error < 1e-8, $"critical curve off by {error:E2} rad");
    }

    [Theory]
    [InlineData(true, 1)]
    [InlineData(true, 2)]
    [InlineData(true, 3)]
    [InlineData(false, 1)]
    [InlineData(false, 2)]
    [InlineData(false, 3)]
    public void EinsteinRingRadiiMatchOrbitQuadrature(bool farSide, int k)
    {
        double target = k * Math.PI;
        double b = farSide ? Solve(x => CompactFlareProfileTests.FastCrossingSweepToInfinity(x) - Math.Asin(x / D), target, 0, Rho, increasing: true)
            : Solve(x => TurningSweepToInfinity(x) - Math.Asin(x / D), target, Rho, MouthRadius, increasing: false);
        double oracle = Math.Asin(b / D);
        double lo = oracle - 1e-7, hi = oracle + 1e-7;
        double gLo = Miss(lo, target, farSide), gHi = Miss(hi, target, farSide);
        for (int widen = 0; widen < 4 && Math.Sign(gLo) == Math.Sign(gHi); widen++)
        {
            lo = oracle - (oracle - lo) * 10; hi = oracle + (hi - oracle) * 10;
            gLo = Miss(lo, target, farSide); gHi = Miss(hi, target, farSide);
        }
        Assert.True(Math.Sign(gLo) != Math.Sign(gHi), $"no ring within 1e-3 rad of the quadrature's α = {oracle}");
        while (hi - lo > 1e-14)
        {
            double mid = 0.5 * (lo + hi), g = Miss(mid, target, farSide);
            if (Math.Sign(g) == Math.Sign(gLo)) { lo = mid; gLo = g; } else hi = mid;
        }
        double alpha = 0.5 * (lo + hi), error = Math.Abs(alpha - oracle);
        _out.WriteLine($"{(farSide ? "far" : "near")} side ring {k}: b = {b:R}, α = {alpha:R} (quadrature {oracle:R}), diff {error:E2} rad");
        Assert.True(error < Tolerance, $"ring radius off by {error:E2} rad");
    }

    /// <summary>
    /// Bound on a ring's image-radius error. The transport integrates at tol 1e-12 (exit directions within 3.4e-11 rad of
    /// quadrature, WormholeAtlasTransportTests), and a ring's radius moves by a direction error over dΦ/dα = D cos α dΦ/db
    /// ≥ 8; the quadratures are good to 1e-13. Measured ≤ 3.0e-13 rad (far ring 1); bound 1e-11. A wrong flare or a
    /// camera-side sweep error of 1e-6 would move a ring by far more.
    /// </summary>
    private const double Tolerance = 1e-11;

    private static bool Crosses(double alpha) => Trace(alpha).Crossings == 1;

    /// <summary>Signed angle in (−π, π] from azimuth <paramref name="target"/> to where the camera ray at α heads once out of the mouths.</summary>
    private static double Miss(double alpha, double target, bool farSide)
    {
        AtlasResult r = Trace(alpha);
        Assert.Equal(farSide ? 1 : 0, r.Crossings);
        Double3 d = (farSide ? B : A).DirectionToLocal(r.Transport.Final.Direction);
        double miss = Math.Atan2(d.Y, d.X) - target;
        return Math.IEEERemainder(miss, 2 * Math.PI);
    }

    private static AtlasResult Trace(double alpha) =>
        AtlasTestKit.Trace(in Transport, A.PointToWorld(new Double3(D, 0, 0)), A.DirectionToWorld(new Double3(-Math.Cos(alpha), Math.Sin(alpha), 0)), out _, out _);

    /// <summary>
    /// Φ∞ of a ray that turns back at r = b (ρ &lt; b &lt; R_m) in the flare, where r = ρ + w f(t), f(t) = 5t⁴/2 − 3t⁵ + t⁶,
    /// t = (ℓ − a)/w. With ℓ = ℓ_t + s², t − t_t = s²/w, so r − b = w(f(t) − f(t_t)) = s²·D with D = (f(t) − f(t_t))/(t − t_t),
    /// a polynomial in t and t_t evaluated without cancellation; dφ/ds = 2s·b/(r√((r − b)(r + b))) = 2b/(r√(D(r + b)))
    /// is then smooth down to the turning point.
    /// </summary>
    internal static double TurningSweepToInfinity(double b)
    {
        double lo = A0, hi = A0 + W;
        for (int i = 0; i < 200 && hi - lo > 1e-15; i++) { double mid = 0.5 * (lo + hi); if (CompactFlareProfileTests.ClosedRadius(mid) < b) lo = mid; else hi = mid; }
        double lt = 0.5 * (lo + hi), tt = (lt - A0) / W;
        double flare = GeodesicTestKit.Integrate(s =>
        {
            double l = lt + s * s, r = CompactFlareProfileTests.ClosedRadius(l);
            return 2 * b / (r * Math.Sqrt(DividedFlare((l - A0) / W, tt) * (r + b)));
        }, 0, Math.Sqrt(A0 + W - lt), 1e-13);
        return 2 * (Math.Asin(b / MouthRadius) + flare);
    }

    /// <summary>(f(x) − f(y))/(x − y) for f(t) = 5t⁴/2 − 3t⁵ + t⁶, as Σ c_n Σ_j x^j y^(n−1−j): no subtraction of near-equal values.</summary>
    private static double DividedFlare(double x, double y)
    {
        static double Sum(double x, double y, int n)
        {
            double total = 0;
            for (int j = 0; j < n; j++) total += Math.Pow(x, j) * Math.Pow(y, n - 1 - j);
            return total;
        }
        return 2.5 * Sum(x, y, 4) - 3 * Sum(x, y, 5) + Sum(x, y, 6);
    }

    /// <summary>The root of f(b) = target in (lo, hi) by bisection on the monotone f, to 1e-15 in b.</summary>
    private static double Solve(Func<double, double> f, double target, double lo, double hi, bool increasing)
    {
        for (int i = 0; i < 200 && hi - lo > 1e-15; i++)
        {
            double mid = 0.5 * (lo + hi);
            if ((f(mid) < target) == increasing) lo = mid; else hi = mid;
        }
        return 0.5 * (lo + hi);
    }
}
