using System;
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
/// A slab whose index depends on y only, n(y) = α + β·y. Translation symmetry in x and z makes the horizontal
/// part of the optical momentum, n·cos θ = n·|t_xz| (θ the angle to the slab plane), an exact invariant C
/// (Snell's law in continuous form), and in the x–y plane the ray has a closed form:
///   dy/dx = tan θ = √(n² − C²)/C  ⇒  dx = C dy / √(n² − C²)  ⇒  x − x_v = (C/β)·arcosh(n/C),
/// i.e. n(y(x)) = C·cosh(β(x − x_v)/C), a catenary with vertex x_v where n = C. Fixing the constant by the start
/// point (x₀, y₀) and slope tan θ₀ (dy/dx = sinh(β(x − x_v)/C) there):
///   y(x) = [C·cosh(β(x − x₀)/C + asinh(tan θ₀)) − α] / β.
/// </summary>
public class GradientSlabTests
{
    // Box of half-size 1 stretched to 4 × 1 × 4 (world x, y, z): u = (y + 1)/2, Linear f = a + b·u with a = 0,
    // b = 1 and amplitude 0.5 gives n = 1 + 0.25·(y + 1) = 1.25 + 0.25·y (all parameters exact in float).
    private const double Alpha = 1.25, Beta = 0.25;
    private readonly ITestOutputHelper _out;
    public GradientSlabTests(ITestOutputHelper output) { _out = output; }

    private static SceneSnapshot Slab() => TransportHarness.Snapshot(new FieldSourceDesc
    {
        Path = "slab", Shape = FieldShapeType.BoxVolume, Flags = FieldFlags.SlabY, Curve = FieldCurveType.Linear,
        A = 0, B = 1, Amplitude = 0.5, ROuter = 1, WorldFromLocal = Affine3.FromTrs(default, default, new Double3(4, 1, 4)),
    });

    private static double N(double y) => Alpha + Beta * y;

    /// <summary>Segment endpoints strictly inside the slab (the step that leaves it straddles the index jump).</summary>
    private static bool Inside(Double3 p) => Math.Abs(p.X) < 4 && Math.Abs(p.Y) < 1 && Math.Abs(p.Z) < 4;

    [Fact]
    public void HorizontalMomentumIsConservedAndPathIsTheCatenary()
    {
        SceneSnapshot slab = Slab();
        double theta0 = -20 * Math.PI / 180;
        var start = new Double3(-3.5, 0, 0);
        var dir = new Double3(Math.Cos(theta0), Math.Sin(theta0), 0);
        double c = N(start.Y) * Math.Cos(theta0);

        foreach (var (kind, h) in new[] { (IntegratorKind.DOPRI5, 0.05), (IntegratorKind.RK4, 0.01) })
        {
            var settings = TransportHarness.Settings(kind, h, tolerance: 1e-11, collisionEvery: 1);
            var sink = new SegmentRecorder();
            TransportResult result = TransportHarness.Trace(slab, settings, new RayState3(start, dir), ref sink);
            Assert.Equal(TerminationCode.Escaped, result.Termination);
            double worstPath = 0;
            int inside = 0;
            foreach (RaySeg s in sink.Segments)
            {
                // n jumps from 1.5 to 1 at the top face and by n(y) − 1 at the sides: the catenary holds up to the
                // first interface (IndexJumpTests checks what happens there).
                if (s.EndEvent != XPrimeRay.RendererCore.Optics.InterfaceEvent.None) break;
                if (!Inside(s.B)) continue;
                inside++;
                double yCatenary = (c * Math.Cosh(Beta * (s.B.X - start.X) / c + Math.Asinh(Math.Tan(theta0))) - Alpha) / Beta;
                worstPath = Math.Max(worstPath, Math.Abs(s.B.Y - yCatenary));
                Assert.Equal(0, s.B.Z, 12); // no force out of the x–y plane
            }
            _out.WriteLine($"{kind}: {inside} points in the slab, worst |y − y_catenary| {worstPath:E3}");
            Assert.True(inside > 50, "the ray must cross the slab");
            // Path tolerance 1e-8: DOPRI5 at 1e-11 and RK4 at h = 0.01 (error ~ h⁴·|y⁽⁵⁾| ~ 1e-9 over ~7 units)
            // are both well inside; a wrong gradient scale (e.g. dropping the 1/(2·rOuter) of du/dy) is O(1).
            Assert.True(worstPath <= 1e-8, $"{kind}: path leaves the catenary by {worstPath:E3}");
        }
    }

    [Fact]
    public void SnellInvariantHoldsFor3DRays()
    {
        SceneSnapshot slab = Slab();
        var start = new Double3(-3, -0.6, -2.5);
        var dir = new Double3(0.7, 0.45, 0.55).Normalized();
        var settings = TransportHarness.Settings(IntegratorKind.DOPRI5, 0.05, tolerance: 1e-12, collisionEvery: 1);
        var recorder = new System.Collections.Generic.List<StepRecord>();
        var integrator = new RecordingIntegrator<DormandPrince5<XPrimeRay.RendererCore.Transport.Grin.GrinState>>(recorder);
        FieldSystem field = slab.FieldSystem;
        var volumes = FieldVolumes.Of(slab);
        var sink = new SegmentRecorder();
        XPrimeRay.RendererCore.Transport.Grin.GrinTransport.Advance(in field, ref integrator, new RayState3(start, dir), in settings, in volumes, ref sink);

        // ∇n ∥ y, so every integrator adds exactly zero to p_x and p_z; the content of this check is therefore that
        // the direction and |p| stay consistent with the index at the current height, n(y)·|t_xz| = C, which
        // fails if |p| drifts away from n(y) (wrong gradient scale, wrong s/σ bookkeeping).
        double c0 = N(start.Y) * Math.Sqrt(dir.X * dir.X + dir.Z * dir.Z);
        double worst = 0, worstShell = 0;
        int checkedSteps = 0;
        foreach (StepRecord r in recorder)
        {
            if (!Inside(r.End.X)) continue;
            checkedSteps++;
            Double3 t = r.End.P.Normalized();
            double invariant = N(r.End.X.Y) * Math.Sqrt(t.X * t.X + t.Z * t.Z);
            worst = Math.Max(worst, Math.Abs(invariant - c0));
            worstShell = Math.Max(worstShell, Math.Abs(r.End.P.Length() - N(r.End.X.Y)));
        }
        _out.WriteLine($"{checkedSteps} states: worst |n cos θ − C| {worst:E3}, worst ||p| − n| {worstShell:E3}");
        Assert.True(checkedSteps > 20);
        // 1e-9 (the issue's): DOPRI5 at 1e-12 keeps the state's relative error ~1e-11 over this short path.
        Assert.True(worst <= 1e-9, $"n cos θ drifts by {worst:E3}");
        Assert.True(worstShell <= 1e-9, $"|p| drifts from n by {worstShell:E3}");
    }
}
