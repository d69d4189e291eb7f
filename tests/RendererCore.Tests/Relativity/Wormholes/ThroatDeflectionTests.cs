using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity.Wormholes;

/// <summary>
/// Throat compositing's tabled ball passage (<see cref="ThroatDeflection"/>) against the per-ray transport it replaces: the
/// same rays, mouths rotated and scaled (2 and ½), compared where they leave the ball.
/// </summary>
public class ThroatDeflectionTests
{
    private readonly ITestOutputHelper _out;
    public ThroatDeflectionTests(ITestOutputHelper output) { _out = output; }

    private static readonly MouthPlacement A = new(0, Affine3.FromTrs(new Double3(3, -2, 1), new Double3(10, 20, 30), Double3.One), 2);
    private static readonly MouthPlacement B = new(1, Affine3.FromTrs(new Double3(-5, 4, 0), new Double3(-40, 0, 70), Double3.One), 0.5);

    private static WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>> Transport(bool composite) =>
        new(AtlasTestKit.TwoUniverses(A, B), new GeodesicSettings(1e-10, maxStep: 1e3, maxSteps: 100_000), 0, 16, 1e4, composite, tabled: composite);

    [Fact]
    public void TabledPassageLeavesWhereTheIntegratedRayLeaves()
    {
        var perRay = Transport(false);
        var tabled = Transport(true);
        var random = new Random(12);
        double worstAngle = 0, worstPoint = 0;
        int crossed = 0, turned = 0;
        for (int i = 0; i < 200; i++)
        {
            // Aim from 10 chart units out at a point of the ball, so every impact parameter in [0, R) comes up.
            Double3 from = RandomUnit(random) * 10, target = RandomUnit(random) * (1.75 * random.NextDouble());
            Double3 origin = A.PointToWorld(from), direction = A.DirectionToWorld((target - from).Normalized());
            double b = Double3.Cross(from, (target - from).Normalized()).Length();
            // Within 1e-3 of b_c = ρ the sweep diverges; the table's interpolation there is the preview's known weak spot.
            if (Math.Abs(b - 1) < 1e-3) continue;
            AtlasResult exact = AtlasTestKit.Trace(in perRay, origin, direction, out List<RaySeg> exactSegments, out _);
            AtlasResult fast = AtlasTestKit.Trace(in tabled, origin, direction, out List<RaySeg> fastSegments, out _);
            // The integrated ray's last chart step may end beyond the ball; its exit line meets the far sphere where it left.
            MouthPlacement exitMouth = exact.Crossings == 1 ? B : A;
            Double3 exactPoint = OnSphere(exactSegments[^1].A, exact.Transport.Final.Direction, exitMouth.Centre, 1.75 * exitMouth.Scale);
            Assert.Equal(exact.Crossings, fast.Crossings);
            Double3 fastPoint;
            if (exact.Crossings == 1)
            {
                crossed++;
                Assert.Equal(TerminationCode.Composited, fast.Transport.Termination);
                Assert.Equal(1, fast.Transport.Universe);
                fastPoint = fast.Transport.Final.Position;
            }
            else
            {
                turned++;
                Assert.Equal(TerminationCode.Escaped, fast.Transport.Termination);
                fastPoint = fastSegments[^1].A;
            }
            double angle = Math.Acos(Math.Clamp(Double3.Dot(exact.Transport.Final.Direction, fast.Transport.Final.Direction), -1, 1));
            worstAngle = Math.Max(worstAngle, angle);
            worstPoint = Math.Max(worstPoint, Double3.Distance(exactPoint, fastPoint));
        }
        _out.WriteLine($"{crossed} crossed, {turned} turned back; worst exit direction {worstAngle:E2} rad, exit point {worstPoint:E2}");
        // The table's interpolation error (256 uniform points per branch, 16 per decade of |b − b_c| in log–log): measured
        // 2.8e-4 rad in direction and 1e-3 in exit point (mouth A's world units, scale 2), on rays up to 1e-3 from b_c.
        // Bounds 1e-3 rad (two thirds of a pixel of the bundled 640-pixel, 55° view) and 3e-3; a wrong sweep sense, plane or
        // side would be off by radians.
        Assert.True(worstAngle < 1e-3, $"exit direction off by {worstAngle} rad");
        Assert.True(worstPoint < 3e-3, $"exit point off by {worstPoint}");
    }

    /// <summary>
    /// The table itself against orbit quadrature (<see cref="CompactFlareProfileTests.FastCrossingSweepToInfinity"/>,
    /// <see cref="AtlasRingTests.TurningSweepToInfinity"/>, less the flat run from infinity to the ball, 2 asin(b/R)), at
    /// impact parameters off the table's points on both branches, built at the renderer's default atlas settings (DOPRI5,
    /// tol 1e-9): what a tabled passage costs in accuracy against the exact geodesic.
    /// </summary>
    [Fact]
    public void TableSweepMatchesOrbitQuadrature()
    {
        var chart = new WormholeChart<CompactFlareProfile>(AtlasTestKit.Flare, double.NaN, MouthPlacement.At(0, Double3.Zero), MouthPlacement.At(1, Double3.Zero));
        var clock = System.Diagnostics.Stopwatch.StartNew();
        // Of, not Build: the atlas render tests at the default settings share this cached table (built once per test process).
        var table = ThroatDeflection.Of<CompactFlareProfile, DormandPrince5<RayState4>>(in chart,
            new GeodesicSettings(1e-9, initialStep: 1e-3, minStep: 1e-10, maxStep: 1e3, maxStepFractionOfRadius: 0.1, maxSteps: 100_000));
        double ms = clock.Elapsed.TotalMilliseconds;
        _out.WriteLine($"table: {table.Points} points, {table.TracedRays} rays, {ms:F0} ms (0 when cached); check rays: sweep {table.MaxSweepError:E2} rad, length {table.MaxLengthError:E2}, meets {table.MeetsTolerance}");
        double r = chart.MouthRadius, worstCross = 0, worstTurn = 0;
        for (int i = 0; i < 23; i++)
        {
            // Irrational spacing, so no sample sits on a table point; down to 1e-3 of each branch from b_c (closer, the
            // quadrature's integrand peaks too sharply for a cheap test).
            double u = (i + 0.5 * Math.Sqrt(2)) / 23.7, gap = Math.Pow(1e-3, u);
            double bc = 1 - gap, bt = 1 + (r - 1) * gap;
            table.Passage(bc, out double sc, out _);
            table.Passage(bt, out double st, out _);
            worstCross = Math.Max(worstCross, Math.Abs(sc - (CompactFlareProfileTests.FastCrossingSweepToInfinity(bc) - 2 * Math.Asin(bc / r))) / Math.Max(1, sc));
            worstTurn = Math.Max(worstTurn, Math.Abs(st - (AtlasRingTests.TurningSweepToInfinity(bt) - 2 * Math.Asin(bt / r))) / Math.Max(1, st));
        }
        _out.WriteLine($"against quadrature (relative to max(1, Δψ)): crossing {worstCross:E2}, turning back {worstTurn:E2}");
        Assert.True(table.MeetsTolerance);
        Assert.True(worstCross < 1e-6 && worstTurn < 1e-6, $"crossing {worstCross:E2}, turning {worstTurn:E2}");
    }

    /// <summary>Where the line through <paramref name="p"/> along unit <paramref name="d"/> last entered the sphere before p (going back).</summary>
    private static Double3 OnSphere(Double3 p, Double3 d, Double3 centre, double radius)
    {
        Double3 q = p - centre;
        double along = Double3.Dot(q, d);
        return p - d * (along - Math.Sqrt(Math.Max(0, along * along - (q.LengthSquared() - radius * radius))));
    }

    private static Double3 RandomUnit(Random r)
    {
        while (true)
        {
            var v = new Double3(2 * r.NextDouble() - 1, 2 * r.NextDouble() - 1, 2 * r.NextDouble() - 1);
            double l = v.Length();
            if (l > 0.1 && l <= 1) return v / l;
        }
    }
}
