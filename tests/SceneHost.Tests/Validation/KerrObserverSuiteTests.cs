using System;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Validation;
using XPrimeRay.SceneHost.Validation.KerrObservers;
using XPrimeRay.SceneHost.Validation.Suites;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Validation;

/// <summary>
/// The kerr-observers suite can fail: a camera told the wrong boost fails the moving-camera case. And its oracle holds up on
/// its own: Teo's orbits are double roots of R, James et al.'s inverse map inverts the forward map, and the covariant frame
/// reproduces the textbook aberration formulas.
/// </summary>
public class KerrObserverSuiteTests(ITestOutputHelper output)
{
    private static KerrCameraSetup Moving => KerrObserverSuite.ShadowSetups.Single(s => s.Name == "circular a=0.999 r=6.03 Kerr").AimedAtShadow();

    [Fact]
    public void AMisSetBoostFailsTheMovingCameraCase()
    {
        var suite = new KerrObserverSuite();
        ValidationCase right = suite.ShadowEdge(Moving, null, null, out _);
        // The renderer told "zamo" (no boost) or an orbit of twice the radius (a slower one), while the oracle keeps the
        // camera's true orbit: the measured edge moves away from the predicted one by far more than the tolerance.
        ValidationCase unboosted = suite.ShadowEdge(Moving, ObserverKind.Zamo, null, out _);
        ValidationCase slower = suite.ShadowEdge(Moving, null, 2 * Moving.Radius, out _);
        output.WriteLine($"right boost {right.Measured:E2} px, none {unboosted.Measured:E2} px, orbit radius 2r {slower.Measured:E2} px (tolerance {right.Tolerance} px)");
        Assert.True(right.Passed, $"the correctly set camera must pass: {right.Measured} px");
        Assert.False(unboosted.Passed);
        Assert.False(slower.Passed);
        // A boost error of β ≈ 0.4 moves the edge by ~tens of degrees of sky: hundreds of pixels at ~5′ per pixel.
        Assert.True(unboosted.Measured > 50 * right.Tolerance && slower.Measured > 50 * right.Tolerance);
    }

    [Theory]
    [InlineData(0.5)]
    [InlineData(0.9)]
    [InlineData(0.999)]
    public void SphericalPhotonOrbitsAreDoubleRootsOfTheRadialPotential(double a)
    {
        // Teo's b(r), q²(r) must make r a double root of R: R(r) = R′(r) = 0 (central difference, h = 1e-6: O(h²) truncation).
        double r1 = SphericalPhotonOrbits.Prograde(1, a), r2 = SphericalPhotonOrbits.Retrograde(1, a);
        for (int i = 0; i <= 20; i++)
        {
            double r = r1 + (r2 - r1) * i / 20;
            double b = SphericalPhotonOrbits.B(1, a, r), q2 = SphericalPhotonOrbits.Q2(1, a, r);
            double R(double x) => new FidoFrame(1, a, x, 1.0).RadialPotential(b, q2);
            const double h = 1e-6;
            double scale = 1 + r * r * r * r;
            Assert.True(Math.Abs(R(r)) < 1e-11 * scale, $"R({r}) = {R(r)}");
            Assert.True(Math.Abs((R(r + h) - R(r - h)) / (2 * h)) < 1e-7 * scale, $"R′({r}) = {(R(r + h) - R(r - h)) / (2 * h)}");
            Assert.True(q2 >= -1e-9, $"q²({r}) = {q2} < 0 inside the photon region");
        }
        // The ends are the circular equatorial orbits: q² = 0 there.
        Assert.True(Math.Abs(SphericalPhotonOrbits.Q2(1, a, r1)) < 1e-9 && Math.Abs(SphericalPhotonOrbits.Q2(1, a, r2)) < 1e-9);
    }

    [Fact]
    public void TheFidoMapsInvertEachOther()
    {
        // Forward: (b, q², signs) → unit FIDO direction; inverse (James et al. A.1): direction → (b, q², signs).
        var rng = new Random(5);
        foreach (var (a, r, th) in new[] { (0.999, 6.03, Math.PI / 2), (0.9, 8.0, 1.0), (0.5, 3.0, 2.6) })
        {
            var fido = new FidoFrame(1, a, r, th);
            for (int i = 0; i < 200; i++)
            {
                double z = 2 * rng.NextDouble() - 1, ph = 2 * Math.PI * rng.NextDouble(), s = Math.Sqrt(1 - z * z);
                var n = new Double3(s * Math.Cos(ph), s * Math.Sin(ph), z);
                (double b, double q2, int sr, int st) = fido.Constants(n);
                Double3 back = fido.PhotonDirection(b, q2, sr, st, out double eF);
                // Rounding amplified by 1/|n_r|, 1/|n_θ| through √R, √Θ: bound 1e-9 for these samples.
                Assert.True((back - n).MaxAbsComponent() < 1e-9, $"direction {n} → (b {b}, q² {q2}) → {back}");
                Assert.True(Math.Abs(back.Length() - 1) < 1e-12 && eF > 0);
            }
        }
    }

    [Fact]
    public void TheCovariantFrameIsJamesEtAlsAberration()
    {
        // A camera on the equator of the Cartesian-BL chart, looking at the hole with up along the spin axis, orbiting with speed β
        // along e_φ̂: its axes are (right, up, forward) = (e_φ̂, −e_θ̂, −e_r̂) boosted, so for an incoming ray seen along N the FIDO
        // direction of motion is James et al.'s (app. A.1, step 3) with y along the motion: n_∥ = (−N_∥ + β)/(1 − βN_∥),
        // n_⊥ = −√(1 − β²) N_⊥/(1 − βN_∥).
        var chart = new KerrChart(KerrChartKind.CartesianBoyerLindquist, 1, 0.999);
        var position = new Double3(6.03, 0, 0);
        double beta = ExpectedCamera.CircularOrbitSpeed(chart, position);
        var camera = new ExpectedCamera(chart, position, new Double3(-1, 0, 0), new Double3(0, 0, 1), beta);
        Assert.InRange(beta, 0.3, 0.6);
        var rng = new Random(9);
        double worst = 0;
        for (int i = 0; i < 200; i++)
        {
            double z = 2 * rng.NextDouble() - 1, ph = 2 * Math.PI * rng.NextDouble(), s = Math.Sqrt(1 - z * z);
            var look = new Double3(s * Math.Cos(ph), s * Math.Sin(ph), z); // (right, up, forward)
            double d = 1 - beta * look.X, g = Math.Sqrt(1 - beta * beta);
            double par = (-look.X + beta) / d, up = -g * look.Y / d, fwd = -g * look.Z / d;
            var expected = new Double3(-fwd, -up, par); // (r̂, θ̂, φ̂): forward = −r̂, up = −θ̂, right = φ̂
            worst = Math.Max(worst, (camera.PhotonDirection(look) - expected).MaxAbsComponent());
            worst = Math.Max(worst, (camera.LookDirection(expected) - look).MaxAbsComponent());
        }
        output.WriteLine($"β = {beta:F6}; worst component difference {worst:E2}");
        // Two closed forms of the same boost: rounding.
        Assert.True(worst < 1e-12, $"worst {worst:E2}");
    }
}
