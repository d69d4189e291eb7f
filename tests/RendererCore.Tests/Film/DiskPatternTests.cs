using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film.Relativistic;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Film;

/// <summary>
/// The disk pattern as the camera sees it: for a far face-on observer of a Kerr disk, the pattern's phase around an image
/// ring advances by m·Ω(r)·Δt between two observer times, with Ω(r) = 1/(r^{3/2} + a) the closed-form prograde Keplerian
/// rate (M = 1) at the ring's disk radius; and the pattern's shapes (arms along logarithmic spirals of the given pitch,
/// spot peaks) against their geometric definitions.
/// </summary>
public class DiskPatternTests(ITestOutputHelper output)
{
    [Theory]
    [InlineData(0.0, 10.0)]
    [InlineData(0.9, 10.0)]
    [InlineData(0.9, 16.0)]
    public void FaceOnPatternPhaseAdvancesByTheKeplerianRate(double spin, double ringRadius)
    {
        const int m = 3, samples = 64;
        const double t1 = 0, t2 = 40, height = 1000;
        var transport = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(new KerrSchildMetric(1, spin),
            new GeodesicSettings(tolerance: 1e-10, escapeRadius: 2000), default, new ThinDisk(6, 20));
        var disk = new AccretionDiskDesc { InnerRadius = 6, OuterRadius = 20, Pattern = DiskPatternKind.Spiral, PatternCount = m, PatternContrast = 0.5, PatternPitch = 90 };
        var early = new RelativisticShading(disk with { Time = t1 }, redshift: true);
        var late = new RelativisticShading(disk with { Time = t2 }, redshift: true);
        // A cone of launch directions from a camera on the axis, aimed to meet the disk near ringRadius: by the axial
        // symmetry every ray of the ring crosses at one radius, at one azimuth offset from its launch azimuth α.
        double re1 = 0, im1 = 0, re2 = 0, im2 = 0, radius = 0, spread = 0;
        for (int k = 0; k < samples; k++)
        {
            double alpha = 2 * Math.PI * k / samples;
            var dir = new Double3(ringRadius * Math.Cos(alpha), ringRadius * Math.Sin(alpha), -height);
            SegmentRecorder rec = new();
            TransportResult r = transport.Advance(new RayState3(new Double3(0, 0, height), dir * (1 / dir.Length())), ref rec);
            Assert.True(r.HitDisk, $"ray {k} ended {r.Termination}");
            if (k == 0) radius = r.DiskRadius;
            spread = Math.Max(spread, Math.Abs(r.DiskRadius - radius));
            double plain = early.Radiance(r.DiskRadius, r.FrequencyRatio).X;
            double f1 = early.DiskRadiance(in r).X / plain, f2 = late.DiskRadiance(in r).X / plain;
            re1 += f1 * Math.Cos(m * alpha); im1 += f1 * Math.Sin(m * alpha);
            re2 += f2 * Math.Cos(m * alpha); im2 += f2 * Math.Sin(m * alpha);
        }
        // f = 1 + c·cos(m(α + δ − Ω·t_emit)) has the m-th Fourier phase −m(δ − Ω·t_emit); 64 samples resolve m = 3 exactly.
        double shift = Math.Atan2(im2, re2) - Math.Atan2(im1, re1);
        shift = Math.IEEERemainder(shift, 2 * Math.PI);
        double expected = Math.IEEERemainder(m * (t2 - t1) / (radius * Math.Sqrt(radius) + spin), 2 * Math.PI);
        output.WriteLine($"a = {spin}, r = {radius:F6} (spread {spread:E1}), shift {shift:R}, expected {expected:R}, error {shift - expected:E2}");
        // The ring's radii agree to the crossing tolerance (10⁻⁹), so Ω varies by ~10⁻¹⁰ around it; Fourier sums of 64
        // terms round at 10⁻¹⁴. 10⁻⁸ rad of the ~1–4 rad shift leaves a wide margin over the measured error.
        Assert.True(spread < 1e-7, $"radii around the ring spread by {spread:E2}");
        Assert.True(Math.Abs(shift - expected) < 1e-8, $"phase shift {shift:R}, expected m·Ω·Δt = {expected:R}");
    }

    [Theory]
    [InlineData(25.0)]
    [InlineData(60.0)]
    public void SpiralArmsFollowLogarithmicSpiralsOfThePitch(double pitch)
    {
        var pattern = new DiskPattern(new AccretionDiskDesc { InnerRadius = 6, OuterRadius = 20, Pattern = DiskPatternKind.Spiral, PatternCount = 2, PatternContrast = 0.8, PatternPitch = pitch });
        // The brightest phase at each radius, found by a fine scan; along an arm dψ/d(ln r) = cot(pitch), i.e. the arm
        // meets every circle at the pitch angle.
        double Brightest(double r)
        {
            double best = 0, bestF = double.NegativeInfinity;
            for (int i = 0; i < 200_000; i++)
            {
                double psi = Math.PI * i / 200_000; // one arm of two lies in [0, π)
                double f = pattern.Emissivity(r, psi);
                if (f > bestF) { bestF = f; best = psi; }
            }
            return best;
        }
        double r1 = 8, r2 = 8.5, psi1 = Brightest(r1), psi2 = Brightest(r2);
        double winding = Math.IEEERemainder(psi2 - psi1, Math.PI) / Math.Log(r2 / r1);
        double measured = Math.Atan(1 / winding) * 180 / Math.PI;
        output.WriteLine($"pitch {pitch}: measured {measured:F5}°");
        // The scan's step π/2·10⁵ over Δψ ≈ 0.06–0.4 rad bounds the angle's error well under 0.01°.
        Assert.True(Math.Abs(measured - pitch) < 0.01, $"arm pitch {measured}°, expected {pitch}°");
        Assert.Equal(1.8, pattern.Emissivity(r1, psi1), 9);
        Assert.Equal(0.2, pattern.Emissivity(r1, psi1 + Math.PI / 2), 9);
    }

    [Fact]
    public void SpotsPeakAtTheirCentresMidwayBetweenTheEdges()
    {
        var pattern = new DiskPattern(new AccretionDiskDesc { InnerRadius = 6, OuterRadius = 20, Pattern = DiskPatternKind.Spots, PatternCount = 4, PatternContrast = 3, PatternWidth = 1 });
        // Spot k sits at r = 13, ψ = kπ/2; the neighbours' Gaussians are exp(−(13√2)²/2) ≈ 10⁻⁷³ away: 1 + c at a centre.
        for (int k = 0; k < 4; k++) Assert.Equal(4, pattern.Emissivity(13, k * Math.PI / 2), 12);
        // One width w from a centre, radially: 1 + c·e^(−1/2).
        Assert.Equal(1 + 3 * Math.Exp(-0.5), pattern.Emissivity(14, 0), 12);
        Assert.Equal(1, pattern.Emissivity(13, Math.PI / 4), 9);
    }

    [Fact]
    public void ThePatternsAzimuthIsMeasuredInThePlacedMetricsOwnFrame()
    {
        var disk = new AccretionDiskDesc { InnerRadius = 6, OuterRadius = 20, Pattern = DiskPatternKind.Spiral, PatternCount = 2, PatternContrast = 0.9, PatternPitch = 40, Time = 30 };
        var placement = Affine3.FromTrs(new Double3(40, -25, 12), new Double3(31, -47, 113), new Double3(1, 1, 1));
        var placed = new RelativisticShading(disk, redshift: true, placement);
        var atOrigin = new RelativisticShading(disk, redshift: true);
        for (int k = 0; k < 12; k++)
        {
            // A crossing in the metric's own frame, and the same crossing moved into the scene by the placement.
            double phi = 0.5 * k, r = 7 + k;
            var local = new Double3(r * Math.Cos(phi), r * Math.Sin(phi), 0);
            var own = new TransportResult { HitDisk = true, DiskRadius = r, FrequencyRatio = 0.9, DiskTime = -100, DiskAngularVelocity = 0.02, Final = new RayState3(local, Double3.UnitZ, 1) };
            TransportResult scene = own with { Final = new RayState3(placement.TransformPoint(local), Double3.UnitZ, 1) };
            Double3 expected = atOrigin.DiskRadiance(in own), got = placed.DiskRadiance(in scene);
            // The placement's inverse round trip moves the point by ~10⁻¹⁴ M, changing the phase by as little.
            Assert.True((got - expected).Length() < 1e-12 * expected.Length(), $"crossing {k}: {got} vs {expected}");
        }
    }

    [Fact]
    public void NoPatternShadesTheDiskAsBefore()
    {
        var disk = new AccretionDiskDesc { InnerRadius = 6, OuterRadius = 20 };
        var shading = new RelativisticShading(disk, redshift: true, Affine3.FromTrs(new Double3(3, 1, 2), new Double3(10, 20, 30), new Double3(1, 1, 1)));
        var r = new TransportResult { HitDisk = true, DiskRadius = 9, FrequencyRatio = 0.8, DiskTime = -90, DiskAngularVelocity = 0.03, Final = new RayState3(new Double3(5, 7, 1), Double3.UnitZ, 1) };
        Assert.False(shading.Pattern.Enabled);
        Assert.Equal(shading.Radiance(9, 0.8), shading.DiskRadiance(in r));
    }
}
