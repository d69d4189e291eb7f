using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// Special-relativistic aberration between the static and the circular-orbit observer at one event of
/// Schwarzschild (M = 1), in both the Schwarzschild and the Kerr–Schild chart.
/// </summary>
/// <remarks>
/// Oracle. The circular observer moves with speed v = √(M/(r − 2M)) along the orbit's direction ê relative to the
/// static one (v = Ωr/√(1 − 2M/r) with Ω = √(M/r³)). With both tetrads built from the same scene axes and forward = ê,
/// the circular tetrad is exactly the pure boost of the static one: the forward axis projected orthogonally to
/// u_c = γ(u_s + v e_f) is γ(v u_s + e_f), and up and right span the same orthogonal 2-plane in both frames.
/// Sign convention: a pixel direction n (ObserverTetrad.Momentum / LocalDirection) is where the observer looks, the
/// traced-back momentum is k = −u + n, and the physical photon moves along −n with 4-momentum ν(1, −n). Boosting
/// ν(1, −n) with velocity v ê gives ν′ = γν(1 + v cosθ) and −k′_∥ = γν(cosθ + v), so the look direction obeys
/// cosθ′ = (cosθ + v)/(1 + v cosθ) — the headlight effect, the sky crowds forward — and the transverse components
/// scale by 1/(γ(1 + v cosθ)), keeping the azimuth about ê. (In terms of the photon's propagation angle α = π − θ
/// this is the textbook cosα′ = (cosα − v)/(1 − v cosα).)
/// </remarks>
public class AberrationTests
{
    private readonly ITestOutputHelper _out;
    public AberrationTests(ITestOutputHelper output) { _out = output; }

    private static readonly double[] PolarDegrees = [0, 20, 45, 70, 90, 110, 135, 160, 180];
    private static readonly double[] AzimuthDegrees = [0, 50, 200];

    /// <summary>Worst component error of the circular observer's look directions against the boost formula.</summary>
    private double WorstAberrationError<TMetric>(TMetric m, Vector4d x, Double3 motion, double r) where TMetric : struct, IMetricField
    {
        var up = new Double3(0, 0, 1);
        var s = ObserverTetrad.Build(in m, in x, ObserverKind.Static, motion, up);
        var c = ObserverTetrad.Build(in m, in x, ObserverKind.Circular, motion, up);
        m.Metric(in x, out Metric4 g);
        double v = Math.Sqrt(1 / (r - 2)), gamma = 1 / Math.Sqrt(1 - v * v);
        // The relative speed the tetrads carry: −g(u_s, u_c) = γ (independent of any photon).
        double worst = Math.Abs(-g.Dot(in s.U, in c.U) - gamma);
        foreach (double pd in PolarDegrees)
            foreach (double ad in AzimuthDegrees)
            {
                double th = pd * Math.PI / 180, ps = ad * Math.PI / 180;
                var n = new Double3(Math.Sin(th) * Math.Cos(ps), Math.Sin(th) * Math.Sin(ps), Math.Cos(th)); // (right, up, forward)
                Vector4d k = s.Momentum(n);
                Double3 seen = c.LocalDirection(in m, in k);
                double doppler = gamma * (1 + v * Math.Cos(th));
                var expected = new Double3(n.X / doppler, n.Y / doppler, (Math.Cos(th) + v) / (1 + v * Math.Cos(th)));
                worst = Math.Max(worst, (seen - expected).MaxAbsComponent());
                // Frequency ratio of the same photon, ν_circ/ν_static = γ(1 + v cosθ) (relativistic Doppler).
                double ratio = g.Dot(in k, in c.U) / g.Dot(in k, in s.U);
                worst = Math.Max(worst, Math.Abs(ratio - doppler) / doppler);
            }
        return worst;
    }

    [Theory]
    [InlineData(4.0)]   // v = 0.707: strong aberration near the photon sphere (circular orbits need r > 3M)
    [InlineData(6.0)]   // ISCO, v = 0.5
    [InlineData(25.0)]  // v = 0.21
    public void CircularObserverSeesTheAberratedSkyInSchwarzschildCoordinates(double r)
    {
        const double phi = 0.7;
        var m = new SchwarzschildMetric(1);
        var x = new Vector4d(0, r, Math.PI / 2, phi);
        double worst = WorstAberrationError(m, x, new Double3(-Math.Sin(phi), Math.Cos(phi), 0), r);
        _out.WriteLine($"Schwarzschild chart r = {r}: worst error {worst:E2}");
        // Everything is closed-form algebra on O(1)–O(r²) metric components (Gram–Schmidt, two inner products):
        // rounding only, measured ≤ 5.9e-16 (r = 4). Bound 1e-12 still fails for any wrong sign of v or a missing γ (errors ≥ 1e-2).
        Assert.True(worst < 1e-12, $"worst error {worst:E2}");
    }

    [Theory]
    [InlineData(4.0)]
    [InlineData(6.0)]
    [InlineData(25.0)]
    public void CircularObserverSeesTheAberratedSkyInKerrSchild(double r)
    {
        // Kerr–Schild's g_ti ≠ 0 makes the chart's radial direction non-orthogonal to u, so Gram–Schmidt does real work
        // on the right axis here; the boost relation must still hold exactly.
        const double phi = 2.3;
        var m = KerrSchildMetric.Schwarzschild(1);
        var x = new Vector4d(0, r * Math.Cos(phi), r * Math.Sin(phi), 0);
        double worst = WorstAberrationError(m, x, new Double3(-Math.Sin(phi), Math.Cos(phi), 0), r);
        _out.WriteLine($"Kerr–Schild chart r = {r}: worst error {worst:E2}");
        // As above (measured ≤ 1.3e-15, at r = 4).
        Assert.True(worst < 1e-12, $"worst error {worst:E2}");
    }
}
