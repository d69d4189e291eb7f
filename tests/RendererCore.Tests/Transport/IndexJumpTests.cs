using System;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Optics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Transport;

/// <summary>
/// Refraction where n jumps at a field's edge, against closed forms: a plane-parallel slab of index n and thickness d
/// shifts a ray at incidence θ sideways by d·sin(θ − θₜ)/cos θₜ and leaves it parallel to itself; the power carried
/// is (1 − R)² with R from Fresnel's sine/tangent laws; rays inside glass beyond asin(1/n) are totally reflected.
/// </summary>
public class IndexJumpTests
{
    private const double Glass = 1.5;
    private readonly ITestOutputHelper _out;
    public IndexJumpTests(ITestOutputHelper output) { _out = output; }

    /// <summary>A homogeneous n = 1.5 slab, |x|, |y| ≤ 10 and |z| ≤ 0.5 (thickness 1): Linear curve a = 1, b = 0, amplitude 0.5.</summary>
    private static SceneSnapshot Slab() => TransportHarness.Snapshot(new FieldSourceDesc
    {
        Path = "fields/slab", Shape = FieldShapeType.BoxVolume, Curve = FieldCurveType.Linear, A = 1, B = 0, Amplitude = Glass - 1,
        ROuter = 1, WorldFromLocal = Affine3.FromTrs(default, default, new Double3(10, 10, 0.5)),
    });

    private static double UnpolarisedR(double n1, double n2, double ti)
    {
        if (ti == 0) return Math.Pow((n1 - n2) / (n1 + n2), 2);
        double tt = Math.Asin(n1 / n2 * Math.Sin(ti));
        double rs = Math.Sin(ti - tt) / Math.Sin(ti + tt), rp = Math.Tan(ti - tt) / Math.Tan(ti + tt);
        return 0.5 * (rs * rs + rp * rp);
    }

    [Theory]
    [InlineData(IntegratorKind.RK4)]
    [InlineData(IntegratorKind.DOPRI5)]
    [InlineData(IntegratorKind.Verlet)]
    public void SlabShiftsRaysSidewaysBySnellsLaw(IntegratorKind kind)
    {
        SceneSnapshot slab = Slab();
        var settings = TransportHarness.Settings(kind, 0.05, collisionEvery: 4);
        double worstShift = 0, worstDirection = 0, worstPower = 0;
        foreach (double deg in new[] { 0.0, 15, 30, 45, 60, 75 })
        {
            double ti = deg * Math.PI / 180;
            var d0 = new Double3(Math.Sin(ti), 0, Math.Cos(ti));
            var p0 = new Double3(-2, 0.3, -3);
            var sink = new SegmentRecorder();
            TransportResult r = TransportHarness.Trace(slab, settings, new RayState3(p0, d0), ref sink);
            Assert.Equal(TerminationCode.Escaped, r.Termination);
            Assert.Equal(2, r.InterfaceEvents);
            Assert.Equal(2, sink.Segments.Count(s => s.EndEvent == InterfaceEvent.Refract));
            // The exit line: through the final point along the final direction; its distance from the entry line.
            var shift = Double3.Cross(r.Final.Position - p0, d0);
            double tt = Math.Asin(Math.Sin(ti) / Glass);
            double expected = Math.Sin(ti - tt) / Math.Cos(tt);
            worstShift = Math.Max(worstShift, Math.Abs(shift.Length() - expected));
            worstDirection = Math.Max(worstDirection, (r.Final.Direction - d0).Length());
            // Entry and exit transmit the same T (Stokes reciprocity), so the followed branch carries (1 − R)².
            worstPower = Math.Max(worstPower, Math.Abs(r.Throughput - Math.Pow(1 - UnpolarisedR(1, Glass, ti), 2)));
            if (kind == IntegratorKind.RK4 && deg == 30) _out.WriteLine($"30°: shift {shift.Length():F12} (closed form {expected:F12})");
        }
        _out.WriteLine($"{kind}: worst shift error {worstShift:E2}, direction {worstDirection:E2}, power {worstPower:E2}");
        // Inside the homogeneous slab every step is exact and the restart moves along the ray, so what is left is the
        // interface location (1e-12·(1 + |x|), |x| ≈ 3) and rounding (measured 2.9e-14; direction 3e-16, power 3e-16).
        Assert.True(worstShift < 1e-10, $"{kind}: lateral shift off by {worstShift:E2}");
        Assert.True(worstDirection < 1e-12, $"{kind}: exit direction off by {worstDirection:E2}");
        Assert.True(worstPower < 1e-13, $"{kind}: carried power off by {worstPower:E2}");
    }

    [Fact]
    public void EveryInterfaceSplitsPowerIntoReflectedAndTransmitted()
    {
        // At each event the loss added is the reflected fraction R and the rest goes on: (1 − loss) multiplies by 1 − R.
        SceneSnapshot slab = Slab();
        var settings = TransportHarness.Settings(IntegratorKind.RK4, 0.05);
        double ti = 50 * Math.PI / 180;
        var sink = new SegmentRecorder();
        TransportResult r = TransportHarness.Trace(slab, settings, new RayState3(new Double3(0, 0, -3), new Double3(Math.Sin(ti), 0, Math.Cos(ti))), ref sink);
        double rEntry = UnpolarisedR(1, Glass, ti);
        double rExit = UnpolarisedR(Glass, 1, Math.Asin(Math.Sin(ti) / Glass));
        Assert.Equal(rEntry, rExit, 14);
        Assert.Equal(1 - (1 - rEntry) * (1 - rExit), r.InterfaceLoss, 14);
    }

    [Fact]
    public void RaysInsideGlassBeyondTheCriticalAngleAreTotallyReflected()
    {
        // Bisect on the launch angle inside the slab for where the first event turns from refraction into total internal
        // reflection; it must sit at the closed-form critical angle asin(1/n).
        SceneSnapshot slab = Slab();
        var settings = TransportHarness.Settings(IntegratorKind.RK4, 0.05, maxSteps: 2000);
        InterfaceEvent FirstEvent(double angle, out RayState3 final)
        {
            var sink = new SegmentRecorder(4);
            TransportResult r = TransportHarness.Trace(slab, settings, new RayState3(default, new Double3(Math.Sin(angle), 0, Math.Cos(angle))), ref sink);
            final = r.Final;
            return sink.Segments.First(s => s.EndEvent != InterfaceEvent.None).EndEvent;
        }
        double lo = 0.5, hi = 1.0;
        Assert.Equal(InterfaceEvent.Refract, FirstEvent(lo, out _));
        Assert.Equal(InterfaceEvent.TotalInternalReflection, FirstEvent(hi, out _));
        for (int k = 0; k < 50; k++)
        {
            double mid = 0.5 * (lo + hi);
            if (FirstEvent(mid, out _) == InterfaceEvent.Refract) lo = mid; else hi = mid;
        }
        double critical = Math.Asin(1 / Glass);
        _out.WriteLine($"critical angle: transport {lo:F15}, closed form {critical:F15}");
        // The decision is sin²θₜ ≥ 1 on the located ray's direction, exact to rounding (measured 1e-16).
        Assert.True(Math.Abs(lo - critical) < 1e-12, $"critical angle off by {lo - critical:E2}");
    }

    [Fact]
    public void ReflectedRayIsTheMirrorImageAndStaysInside()
    {
        SceneSnapshot slab = Slab();
        var settings = TransportHarness.Settings(IntegratorKind.RK4, 0.05);
        double angle = 60 * Math.PI / 180; // incidence 60° on the faces z = ±0.5, beyond the critical 41.8°
        var sink = new SegmentRecorder(1.2);
        TransportResult r = TransportHarness.Trace(slab, settings, new RayState3(default, new Double3(Math.Sin(angle), 0, Math.Cos(angle))), ref sink);
        RaySeg first = sink.Segments.First(s => s.EndEvent != InterfaceEvent.None);
        Assert.Equal(InterfaceEvent.TotalInternalReflection, first.EndEvent);
        Assert.Equal(0.5, first.B.Z, 9);
        Assert.Equal(0.5 * Math.Tan(angle), first.B.X, 9);
        // After the bounce the ray heads down with the same tangential part; TIR loses nothing.
        Assert.Equal(-Math.Cos(angle), r.Final.Direction.Z, 12);
        Assert.Equal(Math.Sin(angle), r.Final.Direction.X, 12);
        Assert.Equal(0, r.InterfaceLoss);
    }
}

/// <summary>A ball lens as a field: n = 1.5 inside a sphere of diameter D with a jump at its rim.</summary>
public class BallLensFieldTests
{
    private readonly ITestOutputHelper _out;
    public BallLensFieldTests(ITestOutputHelper output) { _out = output; }

    [Fact]
    public void ParaxialFocusIsAtNDOverFourNMinusOne()
    {
        const double n = 1.5, radius = 1;
        SceneSnapshot ball = TransportHarness.Snapshot(new FieldSourceDesc
        {
            Path = "fields/ball", Shape = FieldShapeType.SphereRadial, Curve = FieldCurveType.Linear, A = 1, B = 0, Amplitude = n - 1, ROuter = radius,
        });
        double f = n * 2 * radius / (4 * (n - 1)); // effective focal length from the centre
        var settings = TransportHarness.Settings(IntegratorKind.RK4, 0.05);
        foreach (double h in new[] { 1e-3, 2e-3 })
        {
            var sink = new SegmentRecorder();
            TransportResult r = TransportHarness.Trace(ball, settings, new RayState3(new Double3(h, 0, -3), Double3.UnitZ), ref sink);
            Assert.Equal(2, r.InterfaceEvents);
            Double3 p = r.Final.Position, d = r.Final.Direction;
            double zFocus = p.Z - p.X / d.X * d.Z;
            _out.WriteLine($"h = {h}: axis crossing {zFocus:F9}, paraxial f {f}, difference {zFocus - f:E2}");
            // Spherical aberration moves the crossing by O(h²/R) (measured −1.1e-6 at h = 1e-3, ×4 at 2e-3).
            Assert.True(Math.Abs(zFocus - f) < 10 * h * h, $"h = {h}: focus at {zFocus:F9}, expected {f}");
        }
    }
}

/// <summary>
/// A SELFOC rod: n(r) = n₀(1 − A r²/2) inside a box with flat end faces (index jumps at every face). Paraxially the
/// meridional ray equation is x″ = −A x, so a ray entering parallel to the axis at height h crosses the axis after a
/// quarter period π/(2√A) and is back at h, parallel again, after the period 2π/√A; the corrections are O(A h²).
/// </summary>
public class SelfocRodTests
{
    private const double A = 1, N0 = 1.5;
    private readonly ITestOutputHelper _out;
    public SelfocRodTests(ITestOutputHelper output) { _out = output; }

    [Fact]
    public void RodImagesWithPeriodTwoPiOverRootA()
    {
        double period = 2 * Math.PI / Math.Sqrt(A), halfLength = period / 2;
        // Local x, y ∈ [−1, 1] are world ±0.5, so world r² = (x² + y²)/4 in the local variables of the formula.
        SceneSnapshot rod = TransportHarness.Snapshot(new FieldSourceDesc
        {
            Path = "fields/rod", Shape = FieldShapeType.BoxVolume, Curve = FieldCurveType.Expression, ROuter = 1,
            Expression = FormattableString.Invariant($"{N0:R} * (1 - {A:R} * (x^2 + y^2) / 8)"),
            WorldFromLocal = Affine3.FromTrs(default, default, new Double3(0.5, 0.5, halfLength)),
        });
        const double h = 1e-3;
        var settings = TransportHarness.Settings(IntegratorKind.RK4, 0.01);
        var sink = new SegmentRecorder();
        TransportResult r = TransportHarness.Trace(rod, settings, new RayState3(new Double3(h, 0, -halfLength - 1), Double3.UnitZ), ref sink);
        Assert.Equal(2, r.InterfaceEvents); // the two end faces, both at normal incidence
        // First axis crossing inside the rod, by linear interpolation between segment ends (x″ ≈ 0 there).
        RaySeg cross = sink.Segments.First(s => s.A.X > 0 && s.B.X <= 0);
        double zCross = cross.A.Z + (cross.B.Z - cross.A.Z) * cross.A.X / (cross.A.X - cross.B.X);
        double quarter = zCross + halfLength;
        double exitHeight = sink.Segments.Last(s => s.EndEvent == InterfaceEvent.Refract).B.X;
        _out.WriteLine($"quarter period {quarter:F9} (π/2√A = {Math.PI / 2:F9}); exit height {exitHeight:E9} (h = {h}), exit slope {r.Final.Direction.X:E2}");
        // O(A h²) = 1e-6 relative from the profile's departure from paraxial; RK4 at 0.01 adds ~1e-10. Measured: quarter
        // period −4.8e-7 off (3e-7 relative), exit height within 1e-12 of h, exit slope 2.9e-9 (h·2π·phase error).
        Assert.True(Math.Abs(quarter - Math.PI / 2) < 1e-5, $"quarter period {quarter}");
        Assert.True(Math.Abs(exitHeight - h) < 1e-8, $"exit height {exitHeight}");
        Assert.True(Math.Abs(r.Final.Direction.X) < 1e-8, $"exit slope {r.Final.Direction.X}");
    }
}
