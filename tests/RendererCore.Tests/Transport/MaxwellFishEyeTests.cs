using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Transport;

/// <summary>Maxwell's fish-eye images every point P perfectly onto P' = −R²P/|P|² (about the lens centre).</summary>
public class MaxwellFishEyeTests
{
    /// <summary>
    /// n₀ = 2 makes n = 1 on the sphere r = R (the textbook normalisation); the ray paths do not depend on n₀ at
    /// all (the ray equation is invariant under n → c·n), so this choice only fixes where δn changes sign.
    /// rOuter = 6R: every ray used stays within 5R of the centre (asserted), so none meets the support edge,
    /// where n jumps back to 1.
    /// </summary>
    public const double N0 = 2, R = 1, ROuter = 6, MaxRayReach = 5;
    public static readonly Double3 LensCenter = new(0.5, -0.25, 0.125);

    private readonly ITestOutputHelper _out;
    public MaxwellFishEyeTests(ITestOutputHelper output) { _out = output; }

    public static SceneSnapshot Lens() => TransportHarness.Snapshot(new FieldSourceDesc
    {
        Path = "fisheye", Curve = FieldCurveType.MaxwellFishEye, Amplitude = N0, ProfileRadius = R, ROuter = ROuter,
        // A rotation changes nothing for a radial lens; it is here so the local/world mapping is exercised.
        WorldFromLocal = Affine3.FromTrs(LensCenter, new Double3(20, -35, 50), Double3.One),
    });

    /// <summary>Start points (relative to the centre) and launch directions whose circles stay inside the support.</summary>
    public static IEnumerable<(Double3 P, Double3 D)> Rays()
    {
        Double3[] starts = [new(0.5, 0, 0), new(-0.3, 0.4, 0.2), new(0.1, -0.6, 0.45), new(1.4, 0.3, -0.2)];
        Double3[] dirs = [new(0, 1, 0), new(0.3, 0.2, 1), new(-1, 1, -0.5), new(0.4, -1, 0.7), new(-0.2, -0.3, -1)];
        foreach (Double3 p in starts)
        foreach (Double3 d in dirs)
        {
            var circle = new FishEyeCircle(LensCenter, R, LensCenter + p, d);
            if (circle.FarthestFrom(LensCenter) <= MaxRayReach) yield return (LensCenter + p, d.Normalized());
        }
    }

    [Fact]
    public void RaysFromAPointPassThroughItsConjugate()
    {
        SceneSnapshot lens = Lens();
        // MaxStepLength 1e-3 keeps each chord's sagitta below κh²/8 ≤ 1e-7 R (every circle has radius ≥ |P'−P|/2
        // ≥ 0.6 R here), so the closest approach of the polyline is within 1e-7 R of the true curve's.
        var settings = TransportHarness.Settings(IntegratorKind.DOPRI5, 1e-3, tolerance: 1e-10, maxStep: 1e-3, collisionEvery: 1);
        int count = 0;
        double worstMiss = 0, worstOffCircle = 0;
        foreach (var (p, d) in Rays())
        {
            count++;
            Double3 conjugate = FishEyeCircle.Conjugate(LensCenter, R, p);
            var circle = new FishEyeCircle(LensCenter, R, p, d);
            // Trace just past the arc length at which the circle reaches P' (the circle only says when to stop).
            var (result, segments) = TransportHarness.Trace(lens, settings, p, d, stopAfterLength: circle.ArcLengthTo(conjugate) + 0.05);
            Assert.Equal(TerminationCode.Stopped, result.Termination);
            double miss = double.PositiveInfinity, offCircle = 0;
            foreach (RaySeg s in segments)
            {
                miss = Math.Min(miss, TransportHarness.DistanceToSegment(conjugate, s.A, s.B));
                offCircle = Math.Max(offCircle, circle.DistanceTo(s.B));
                Assert.True((s.B - LensCenter).Length() < ROuter, "ray left the support");
            }
            worstMiss = Math.Max(worstMiss, miss);
            worstOffCircle = Math.Max(worstOffCircle, offCircle);
            // Tolerance 1e-6 R (the issue's): sagitta ≤ 1e-7 R plus DOPRI5's global error at 1e-10 over ≤ 16 R.
            Assert.True(miss <= 1e-6 * R, $"ray from {p} along {d} misses P' by {miss:E3}");
            // The same rays also lie on their circles (a second, independent consequence of the same theory).
            Assert.True(offCircle <= 1e-6 * R, $"ray from {p} along {d} leaves its circle by {offCircle:E3}");
        }
        _out.WriteLine($"{count} rays: worst miss of P' {worstMiss:E3}, worst distance from the circle {worstOffCircle:E3}");
        Assert.True(count >= 12, $"only {count} rays qualified");
    }
}
