using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The shadow of a Kerr hole (M = 1, a = 0.9) seen edge-on by a distant static observer, through the tetrad camera
/// and the film transport, against Bardeen's critical curve of spherical photon orbits (closed form here).
/// </summary>
public class KerrShadowTests(ITestOutputHelper output)
{
    private const double A = 0.9, D = 1000;

    /// <summary>ξ = L/E and η = Q/E² of the spherical photon orbit at Boyer–Lindquist radius r (M = 1).</summary>
    private static (double Xi, double Eta) Orbit(double r)
    {
        double xi = -(r * r * r - 3 * r * r + A * A * r + A * A) / (A * (r - 1));
        double eta = r * r * r * (4 * A * A - r * (r - 3) * (r - 3)) / (A * A * (r - 1) * (r - 1));
        return (xi, eta);
    }

    /// <summary>Bardeen's curve edge-on: α = −ξ, β = √η, as radius at screen angle φ (0 … π, from the +α axis).</summary>
    private static double CriticalRadius(double phi)
    {
        double r1 = 2 * (1 + Math.Cos(2.0 / 3 * Math.Acos(-A))), r2 = 2 * (1 + Math.Cos(2.0 / 3 * Math.Acos(A)));
        double Angle(double r) { var (xi, eta) = Orbit(r); return Math.Atan2(Math.Sqrt(Math.Max(0, eta)), -xi); }
        double lo = r1, hi = r2; // the angle runs monotonically from Angle(r1) to Angle(r2)
        bool rising = Angle(r2) > Angle(r1);
        for (int i = 0; i < 200; i++)
        {
            double mid = 0.5 * (lo + hi);
            if ((Angle(mid) < phi) == rising) lo = mid; else hi = mid;
        }
        var (x, e) = Orbit(0.5 * (lo + hi));
        return Math.Sqrt(x * x + Math.Max(0, e));
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(45.0)]
    [InlineData(90.0)]
    [InlineData(135.0)]
    [InlineData(180.0)]
    public void CaptureBoundaryMatchesBardeensCurve(double phiDegrees)
    {
        double phi = phiDegrees * Math.PI / 180;
        // Observer on +x, looking at the hole; right = +y (the α direction), up = +z (the spin axis, β).
        var launch = new TetradLaunch(ObserverKind.Static, 0, new Double3(D, 0, 0), new Double3(0, 1, 0), new Double3(0, 0, 1), new Double3(-1, 0, 0));
        var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(new KerrSchildMetric(1, A),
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
        double measured = 0.5 * (lo + hi), expected = CriticalRadius(phi);
        // One pixel of a 512² film spanning ±8 M (a field that frames the whole shadow) is 16/512 = 0.031 M. The bisection
        // resolves 7.5/2¹⁶ ≈ 10⁻⁴ M; the far-field map b(ψ) is good to ~b·M/D ≈ 5·10⁻³ M.
        output.WriteLine($"φ = {phiDegrees}°: boundary {measured:F5} M, Bardeen {expected:F5} M, difference {measured - expected:E2}");
        Assert.True(Math.Abs(measured - expected) < 16.0 / 512, $"φ = {phiDegrees}°: boundary {measured}, Bardeen {expected}");
    }

    private struct Sink : ISegmentSink
    {
        public readonly bool Accept(in RaySeg segment) => true;
    }
}
