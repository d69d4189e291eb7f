using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Optics;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Optics;

/// <summary>
/// Fresnel weights against Fresnel's own sine and tangent laws, r_s = −sin(θᵢ − θₜ)/sin(θᵢ + θₜ),
/// r_p = tan(θᵢ − θₜ)/tan(θᵢ + θₜ) (an independent form of the same physics, written with angles instead of
/// cosines), and the energy balance R + T = 1 with T computed from the transmission amplitudes.
/// </summary>
public class FresnelTests
{
    private static readonly (double N1, double N2)[] Pairs = [(1, 1.5), (1.5, 1), (1.33, 1.7), (2.4, 1.0003)];

    [Fact]
    public void ReflectanceMatchesTheSineAndTangentLawsAveragedOverPolarisations()
    {
        double worst = 0;
        foreach (var (n1, n2) in Pairs)
        for (double deg = 0.5; deg < 90; deg += 0.5)
        {
            double ti = deg * Math.PI / 180;
            double st = n1 / n2 * Math.Sin(ti);
            if (st >= 1) continue;
            double tt = Math.Asin(st);
            double rs = -Math.Sin(ti - tt) / Math.Sin(ti + tt), rp = Math.Tan(ti - tt) / Math.Tan(ti + tt);
            double expected = 0.5 * (rs * rs + rp * rp);
            worst = Math.Max(worst, Math.Abs(Fresnel.Reflectance(n1, n2, Math.Cos(ti)) - expected));
        }
        // Both forms are exact; they differ by rounding of a few operations on O(1) numbers (measured 4e-16).
        Assert.True(worst < 1e-13, $"worst |R − R_closed| = {worst:E2}");
        // Normal incidence, where the angle forms are 0/0: R = ((n₁ − n₂)/(n₁ + n₂))².
        Assert.Equal(0.04, Fresnel.Reflectance(1, 1.5, 1), 15);
    }

    [Fact]
    public void ReflectedAndTransmittedPowerAddUpToOneAtEveryAngle()
    {
        double worst = 0;
        foreach (var (n1, n2) in Pairs)
        for (double c = 1e-3; c <= 1; c += 1e-3)
        {
            if (double.IsNaN(Fresnel.TransmittedCosine(n1, n2, c))) continue;
            worst = Math.Max(worst, Math.Abs(Fresnel.Reflectance(n1, n2, c) + Fresnel.Transmittance(n1, n2, c) - 1));
        }
        // T comes from t_s, t_p and the beam-area ratio, not from 1 − R: agreement is rounding (measured 7e-16).
        Assert.True(worst < 1e-13, $"worst |R + T − 1| = {worst:E2}");
    }

    [Fact]
    public void BeyondTheCriticalAngleAllPowerIsReflected()
    {
        double critical = Math.Asin(1 / 1.5);
        Assert.Equal(1, Fresnel.Reflectance(1.5, 1, Math.Cos(critical + 1e-6)));
        Assert.Equal(0, Fresnel.Transmittance(1.5, 1, Math.Cos(critical + 1e-6)));
        Assert.True(Fresnel.Reflectance(1.5, 1, Math.Cos(critical - 1e-6)) < 1);
    }

    [Fact]
    public void RefractedDirectionObeysSnellsLawInThePlaneOfIncidence()
    {
        var normal = new Double3(0, 0, 1);
        foreach (double deg in new[] { 0.0, 10, 30, 60, 85 })
        {
            double ti = deg * Math.PI / 180;
            var d = new Double3(Math.Sin(ti), 0, -Math.Cos(ti));
            Assert.True(Interface.Refract(d, normal, 1, 1.5, out Double3 t));
            // n₁ sin θᵢ = n₂ sin θₜ, the ray stays in the x–z plane and keeps going down.
            Assert.Equal(Math.Sin(ti), 1.5 * t.X, 14);
            Assert.Equal(0, t.Y, 15);
            Assert.True(t.Z < 0);
            Assert.Equal(1, t.Length(), 14);
        }
    }
}
