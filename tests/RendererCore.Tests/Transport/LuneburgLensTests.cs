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

/// <summary>
/// Luneburg's lens n = √(2 − (r/R)²) images a plane wave onto the antipodal point of the sphere: every ray of
/// a beam travelling along +z leaves the sphere at (0, 0, R), whatever its height (Luneburg 1944).
/// </summary>
public class LuneburgLensTests
{
    private const double R = 1;
    private readonly ITestOutputHelper _out;
    public LuneburgLensTests(ITestOutputHelper output) { _out = output; }

    private static SceneSnapshot Lens() => TransportHarness.Snapshot(
        new FieldSourceDesc { Path = "lens", Curve = FieldCurveType.Luneburg, ROuter = R, ProfileRadius = R });

    public static IEnumerable<object[]> Heights()
    {
        // In the x–z plane, and off it; up to 0.85 R (nearer grazing the entry is ill-conditioned).
        double[][] offsets = [[0.05, 0], [0.3, 0], [0.6, 0], [0.85, 0], [-0.45, 0], [0.3, -0.4], [-0.5, 0.5], [0, 0.7]];
        foreach (double[] o in offsets) yield return [o[0], o[1]];
    }

    /// <summary>
    /// The emergent ray is straight (n ≡ 1 outside the ball), so tracing the final line back to the sphere gives
    /// the exit point exactly for the computed ray, without interpolating between steps.
    /// </summary>
    private static Double3 ExitPoint(in TransportResult r)
    {
        Double3 x = r.Final.Position, d = r.Final.Direction;
        double b = Double3.Dot(x, d), c = x.LengthSquared() - R * R;
        double t = b - Math.Sqrt(b * b - c); // distance back along −d to the nearer intersection: where it left
        return x - d * t;
    }

    [Theory]
    [MemberData(nameof(Heights))]
    public void CollimatedBeamFocusesOnAntipode(double x0, double y0)
    {
        SceneSnapshot lens = Lens();
        var focus = new Double3(0, 0, R);
        var origin = new Double3(x0, y0, -3);
        // Tolerance 1e-6 R (the issue's). Measured: DOPRI5 (tol 1e-10) ≤ 7e-11 R, RK4 (h = 1e-3) ≤ 4e-8 R. RK4's
        // miss scales as h² rather than h⁴ (1.5e-8 → 2.7e-7 → 2.2e-6 for h = 1e-3, 4e-3, 1.6e-2): the step that
        // straddles the rim, where ∇n jumps from 0 to 1/R, loses order. The jump is radial, so it cannot change
        // the ray's angular momentum x × p, which is why the loss is only to second order and not to first.
        foreach (var (kind, h) in new[] { (IntegratorKind.DOPRI5, 0.05), (IntegratorKind.RK4, 1e-3) })
        {
            var settings = TransportHarness.Settings(kind, h, tolerance: 1e-10, collisionEvery: 8);
            var (result, _) = TransportHarness.Trace(lens, settings, origin, Double3.UnitZ);
            Assert.Equal(TerminationCode.Escaped, result.Termination);
            double miss = (ExitPoint(result) - focus).Length();
            _out.WriteLine($"{kind} h={h} ({x0},{y0}): exit miss {miss:E3}, steps {result.Steps}, rejected {result.RejectedSteps}");
            Assert.True(miss <= 1e-6 * R, $"{kind}: exit point misses the antipode by {miss:E3}");
        }
    }
}
