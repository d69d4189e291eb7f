using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity.Wormholes;

/// <summary>
/// Rays through <see cref="WormholeAtlasTransport{TProfile, TIntegrator}"/>: straight in each universe, curved only inside a
/// mouth's ball. Mouth A sits rotated and scaled by 2 in universe 0, mouth B rotated and scaled by ½ in universe 1, so a
/// mistake in either placement or in the chart map shows.
/// </summary>
public class WormholeAtlasTransportTests
{
    private readonly ITestOutputHelper _out;
    public WormholeAtlasTransportTests(ITestOutputHelper output) { _out = output; }

    private static readonly MouthPlacement A = new(0, Affine3.FromTrs(new Double3(3, -2, 1), new Double3(10, 20, 30), Double3.One), 2);
    private static readonly MouthPlacement B = new(1, Affine3.FromTrs(new Double3(-5, 4, 0), new Double3(-40, 0, 70), Double3.One), 0.5);
    private static readonly WormholeSceneGraph<CompactFlareProfile> Graph = AtlasTestKit.TwoUniverses(A, B);

    /// <summary>A ray in mouth A's equatorial plane, coming from far along local +x with impact parameter b (chart units) towards −x.</summary>
    private static (Double3 Origin, Double3 Direction) Incoming(double b) =>
        (A.PointToWorld(new Double3(40, b, 0)), A.DirectionToWorld(new Double3(-1, 0, 0)));

    [Fact]
    public void RayThatMissesEveryMouthIsOneExactStraightSegment()
    {
        var transport = AtlasTestKit.Transport(Graph);
        (Double3 origin, Double3 direction) = Incoming(1.76);  // just beyond R_m = 1.75
        AtlasResult r = AtlasTestKit.Trace(in transport, origin, direction, out List<RaySeg> segments, out List<ThroatCrossing> crossings);
        Assert.Equal(TerminationCode.Escaped, r.Transport.Termination);
        Assert.Equal(0, r.MouthVisits);
        Assert.Empty(crossings);
        RaySeg s = Assert.Single(segments);
        // Flat space outside the mouth: the segment is the ray itself (bound 0) and the direction is untouched, bit for bit.
        Assert.Equal(0, s.RadiusBound);
        Assert.Equal(origin, s.A);
        Assert.Equal(direction, r.Transport.Final.Direction);
        Assert.Equal(0, s.Universe);
        Assert.True(Math.Abs(s.B.Length() - 1e4) < 1e-8, "ends on the escape sphere");
    }

    /// <summary>
    /// b &lt; ρ: the ray passes into universe 1. It sweeps Φ∞ = 2(asin(b/R_m) + flare + cylinder) from its incoming to its
    /// outgoing asymptote (quadrature, <see cref="CompactFlareProfileTests.CrossingSweepToInfinity"/>), so it leaves mouth B
    /// along B's local (cos Φ∞, sin Φ∞, 0), on a line whose distance from B's centre is b in B's scale.
    /// </summary>
    [Theory]
    [InlineData(0.3)]
    [InlineData(0.9)]
    public void ThroatCrossingRayLeavesAlongTheQuadratureAsymptote(double b)
    {
        var transport = AtlasTestKit.Transport(Graph);
        (Double3 origin, Double3 direction) = Incoming(b);
        AtlasResult r = AtlasTestKit.Trace(in transport, origin, direction, out List<RaySeg> segments, out List<ThroatCrossing> crossings);
        double sweep = CompactFlareProfileTests.CrossingSweepToInfinity(b);
        Double3 expected = B.DirectionToWorld(new Double3(Math.Cos(sweep), Math.Sin(sweep), 0));
        Double3 d = r.Transport.Final.Direction, p = r.Transport.Final.Position;
        double angle = (d - expected).Length();
        double offset = Double3.Cross(p - B.Centre, d).Length() / B.Scale;
        _out.WriteLine($"b = {b}: Φ∞ = {sweep:R}, direction off by {angle:E2} rad, impact {offset:R}, {r.Transport.Steps} steps, {segments.Count} segments");
        Assert.Equal(TerminationCode.Escaped, r.Transport.Termination);
        Assert.Equal(1, r.Transport.Universe);
        Assert.Equal(1, r.Crossings);
        // Chart integration at tol 1e-12 (CompactFlareProfileTests measured 3e-11 / 8e-11 in the swept angle for these b);
        // the straight runs and frame maps add rounding. Bound 1e-9 rad and 1e-9 in the impact parameter.
        Assert.True(angle < 1e-9, $"direction {d} vs {expected}");
        Assert.True(Math.Abs(offset - b) < 1e-9, $"impact parameter {offset:R} vs {b}");
        ThroatCrossing c = Assert.Single(crossings);
        Assert.Equal((0, 0, 1), (c.Wormhole, c.FromUniverse, c.ToUniverse));
        // The crossing point is located at ℓ = 0, on the throat sphere r = ρ: ρ·scale from each centre, to rounding.
        Assert.Equal(A.Scale, (c.FromPoint - A.Centre).Length(), 12);
        Assert.Equal(B.Scale, (c.ToPoint - B.Centre).Length(), 12);
        // Segments: universe 0 up to the crossing, 1 after; consecutive segments of one universe join.
        int switches = 0;
        for (int i = 1; i < segments.Count; i++)
        {
            if (segments[i].Universe != segments[i - 1].Universe) { switches++; continue; }
            double scale = segments[i].Universe == 0 ? A.Scale : B.Scale;
            Assert.True((segments[i].A - segments[i - 1].B).Length() < 1e-12 * 40 * scale, $"gap at segment {i}");
        }
        Assert.Equal(1, switches);
        Assert.Equal(0, segments[0].Universe);
        // Outside the support space is flat: the runs to and from the balls are exact straight segments (bound 0) along
        // the ray's own line, and no segment with both ends outside the balls is curved.
        RaySeg first = segments[0], last = segments[^1];
        Assert.Equal((0.0, 0.0), (first.RadiusBound, last.RadiusBound));
        Assert.Equal(origin, first.A);
        Assert.True(Double3.Cross(first.B - first.A, direction).Length() < 1e-15 * (first.B - first.A).Length(), "the approach is the camera ray's line");
        Assert.True(Double3.Cross(last.B - last.A, d).Length() < 1e-15 * (last.B - last.A).Length(), "the exit run is the final direction's line");
        foreach (RaySeg s in segments)
        {
            MouthPlacement m = s.Universe == 0 ? A : B;
            double radius = 1.75 * m.Scale * (1 + 1e-12);
            if ((s.A - m.Centre).Length() > radius && (s.B - m.Centre).Length() > radius) Assert.Equal(0, s.RadiusBound);
        }
    }

    [Fact]
    public void RaysThroughTheMouthCrossExactlyWhenBIsBelowTheThroatRadius()
    {
        // The seam: every ray aimed at or near the mouth ends cleanly in a sky, so identical skies on both sides give a
        // uniform image. For Φ = 0 and r ≥ ρ a ray crosses iff b < ρ (no turning point r = b exists); b > ρ turns in the flare.
        var transport = AtlasTestKit.Transport(Graph, tolerance: 1e-9);
        var rng = new Random(3);
        for (int i = 0; i < 200; i++)
        {
            double b = rng.NextDouble() * 1.9, tilt = rng.NextDouble() * 2 * Math.PI;
            if (Math.Abs(b - 1) < 0.01) continue;  // rays winding at the throat's circular orbit take arbitrarily many turns
            var local = new Double3(40, b * Math.Cos(tilt), b * Math.Sin(tilt));
            AtlasResult r = AtlasTestKit.Trace(in transport, A.PointToWorld(local), A.DirectionToWorld(new Double3(-1, 0, 0)), out _, out _);
            Assert.Equal(TerminationCode.Escaped, r.Transport.Termination);
            Assert.Equal(b < 1 ? 1 : 0, r.Transport.Universe);
            Assert.Equal(b < 1 ? 1 : 0, r.Crossings);
            Assert.Equal(b < 1.75 ? 1 : 0, r.MouthVisits);
        }
    }

    [Fact]
    public void LoopingMouthEndsRaysByTheCrossingBudget()
    {
        // One universe, mouth B turned half round and 10 away, facing A: a radial ray leaving B heads straight back into A.
        var loop = new WormholeSceneGraph<CompactFlareProfile>(1, [new WormholeChart<CompactFlareProfile>(AtlasTestKit.Flare, double.NaN,
            MouthPlacement.At(0, default), new MouthPlacement(0, Affine3.FromTrs(new Double3(10, 0, 0), new Double3(0, 0, 180), Double3.One)))]);
        Assert.True(loop.HasCycles);
        var transport = AtlasTestKit.Transport(loop, budget: 5);
        AtlasResult r = AtlasTestKit.Trace(in transport, new Double3(5, 0, 0), new Double3(-1, 0, 0), out _, out List<ThroatCrossing> crossings);
        Assert.Equal(TerminationCode.CrossingBudget, r.Transport.Termination);
        Assert.Equal(5, r.Crossings);
        Assert.Equal(5, crossings.Count);
        // Each lap: 10 − 2R_m = 6.5 straight between the mouths, plus the embedded radial run R_m − ρ = 0.75 in each ball
        // (the path length is the scene's, along r; the cylinder adds none). Straight runs and radial chart steps: rounding only.
        for (int i = 1; i < crossings.Count; i++)
            Assert.Equal(8.0, crossings[i].PathLength - crossings[i - 1].PathLength, 9);
        foreach (ThroatCrossing c in crossings)
        {
            Assert.Equal((0, 0), (c.FromUniverse, c.ToUniverse));
            // On the throat sphere, on the axis between the mouths: (1, 0, 0) seen from A, (9, 0, 0) from B (rounding).
            Assert.True((c.FromPoint - new Double3(1, 0, 0)).Length() < 1e-9 && (c.ToPoint - new Double3(9, 0, 0)).Length() < 1e-9, $"{c}");
        }
    }

    [Fact]
    public void CameraInsideTheFarMouthStartsInTheChart()
    {
        // A camera in universe 1 inside mouth B's ball looking at its throat (radially inward) ends in universe 0, leaving A
        // radially: out along A's local direction of the camera's position.
        var transport = AtlasTestKit.Transport(Graph, startUniverse: 1);
        Double3 localDir = new Double3(1, 2, -0.5).Normalized();
        Double3 camera = B.PointToWorld(localDir * 1.6);
        AtlasResult r = AtlasTestKit.Trace(in transport, camera, B.DirectionToWorld(-localDir), out _, out _, universe: 1);
        Assert.Equal(TerminationCode.Escaped, r.Transport.Termination);
        Assert.Equal(0, r.Transport.Universe);
        // Radial: no angular momentum, so the direction is exact up to the integrator's k^θ, k^φ (0 here) and rounding.
        Assert.True((r.Transport.Final.Direction - A.DirectionToWorld(localDir)).Length() < 1e-12);
    }

    /// <summary>
    /// A point-like source far out in universe 1, at direction (cos ψ, sin ψ, 0) from mouth B (its frame). Its primary image
    /// is the ray with Φ∞(b₁) = ψ, its secondary image the ray on the other side of the mouth, winding the other way, with
    /// Φ∞(b₂) = 2π − ψ (Φ∞ from quadrature, the roots by the Illinois method on it). Both traced rays must leave B towards
    /// the source.
    /// </summary>
    [Fact]
    public void PrimaryAndSecondaryImagesOfAFarSourceMatchQuadrature()
    {
        const double psi = 1.0;
        double b1 = Root(psi), b2 = Root(2 * Math.PI - psi);
        var transport = AtlasTestKit.Transport(Graph);
        Double3 source = B.DirectionToWorld(new Double3(Math.Cos(psi), Math.Sin(psi), 0));
        foreach ((double b, string image) in new[] { (b1, "primary"), (-b2, "secondary") })
        {
            AtlasResult r = AtlasTestKit.Trace(in transport, A.PointToWorld(new Double3(40, b, 0)), A.DirectionToWorld(new Double3(-1, 0, 0)), out _, out _);
            double angle = (r.Transport.Final.Direction - source).Length();
            _out.WriteLine($"{image}: b = {b:R}, leaves {angle:E2} rad from the source direction");
            Assert.Equal(1, r.Transport.Universe);
            // As the exit-direction test (tol 1e-12, measured ≤ 3.4e-11 there), plus the root's 1e-13 in b times dΦ∞/db ~ 10.
            Assert.True(angle < 1e-9, $"{image} image ray leaves {angle:E2} rad off the source");
        }
        Assert.True(b2 > b1, "the secondary image lies closer to the throat's edge");
    }

    /// <summary>b ∈ (0, ρ) with Φ∞(b) = <paramref name="target"/>: Illinois on the increasing quadrature Φ∞, to 1e-13 in b.</summary>
    private static double Root(double target)
    {
        double lo = 0, hi = 0.95, fLo = -target, fHi = CompactFlareProfileTests.FastCrossingSweepToInfinity(hi) - target;
        int kept = 0;
        for (int i = 0; i < 80 && hi - lo > 1e-13; i++)
        {
            double mid = (lo * fHi - hi * fLo) / (fHi - fLo);
            double f = CompactFlareProfileTests.FastCrossingSweepToInfinity(mid) - target;
            if (f < 0) { lo = mid; fLo = f; if (kept == 1) fHi *= 0.5; kept = 1; }
            else { hi = mid; fHi = f; if (kept == -1) fLo *= 0.5; kept = -1; }
            if (f == 0) return mid;
        }
        return 0.5 * (lo + hi);
    }
}
