using System;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Optics;
using XPrimeRay.SceneHost.Tracing;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Tracing;

/// <summary>
/// Dielectrics whose interior is a field (material "interior"): trace follows the refracted ray through the field's own
/// transport inside the object, and the oracles are the homogeneous glass, the Luneburg focus and the SELFOC period.
/// </summary>
public class InteriorFieldTraceTests
{
    private static TraceReport TraceIn(string scene, Double3 from, Double3 direction, string? obj = null) => TraceScenes.TraceIn(scene, from, direction, obj);

    [Theory]
    [InlineData(0.3, 0.0)]
    [InlineData(0.7, 0.2)]
    public void AUniformInteriorFieldEqualsTheHomogeneousGlassOfItsIndex(double x, double y)
    {
        // The field's support (radius 1.5) contains the ball, so its constant δn = 0.5 is the whole interior: n = 1.5.
        const string Glass = """
            { "format": "xprimeray-scene/1",
              "materials": { "glass": { "type": "dielectric", "ior": 1.5 } },
              "objects": [ { "type": "sphere", "radius": 1, "material": "glass" } ] }
            """;
        const string Filled = """
            { "format": "xprimeray-scene/1",
              "fields": [ { "name": "inside", "curve": "Linear", "a": 1, "b": 0, "amplitude": 0.5, "rOuter": 1.5 } ],
              "materials": { "glass": { "type": "dielectric", "interior": "inside" } },
              "objects": [ { "type": "sphere", "radius": 1, "material": "glass" } ] }
            """;
        var from = new Double3(x, y, -3);
        TraceReport a = TraceIn(Glass, from, Double3.UnitZ), b = TraceIn(Filled, from, Double3.UnitZ);
        Assert.Equal(2, a.Interfaces.Count);
        Assert.Equal(a.Interfaces.Select(e => e.Event), b.Interfaces.Select(e => e.Event));
        // ∇n = 0 inside, so the field's transport flies the same straight chords: agreement to rounding of the
        // hit points (1e-12 relative; the spawn offsets are identical), not to an integration tolerance.
        for (int i = 0; i < a.Interfaces.Count; i++)
        {
            Assert.True((a.Interfaces[i].Position - b.Interfaces[i].Position).Length() < 1e-12, $"event {i}: {a.Interfaces[i].Position} vs {b.Interfaces[i].Position}");
            Assert.Equal(a.Interfaces[i].OtherBranchWeight, b.Interfaces[i].OtherBranchWeight, 12);
        }
        Assert.True((a.Transport.Final.Direction - b.Transport.Final.Direction).Length() < 1e-12);
        Assert.Equal(a.Transport.InterfaceLoss, b.Transport.InterfaceLoss, 12);
        // The ray really bent inside the filled ball (refraction at n = 1.5, not a pass-through).
        Assert.True((b.Transport.Final.Direction - Double3.UnitZ).Length() > 1e-2);
    }

    [Theory]
    [InlineData(0.2)]
    [InlineData(0.5)]
    [InlineData(0.8)]
    public void ALuneburgBallFocusesParallelRaysOnItsAntipode(double h)
    {
        // n = √(2 − r²) inside a unit ball meets n = 1 at its surface: no jump, no reflection, and every ray parallel to
        // +z leaves through the antipode (0, 0, 1) (Luneburg 1944), whatever its height h.
        const string Scene = """
            { "format": "xprimeray-scene/1",
              "fields": [ { "name": "lens", "profile": "Luneburg", "rOuter": 1 } ],
              "materials": { "lens": { "type": "dielectric", "interior": "lens" } },
              "objects": [ { "type": "sphere", "radius": 1, "material": "lens" } ],
              "render": { "integrator": "DOPRI5", "tolerance": 1e-11 } }
            """;
        TraceReport r = TraceIn(Scene, new Double3(h, 0, -3), Double3.UnitZ);
        Assert.Equal(2, r.Interfaces.Count);
        Assert.All(r.Interfaces, e => Assert.Equal(0, e.OtherBranchWeight, 12)); // no index jump: R = 0
        Double3 exit = r.Interfaces[1].Position;
        // DOPRI5 at 1e-11 per step over ~10² steps; the hit is located on the chord between steps that are curved by
        // O(h²κ) — the refined hit search brings it to τ = 1e-6 of the scene size. Measured 2.2e-9, 9.8e-8, 1.4e-8 at h = 0.2, 0.5, 0.8 (docs/VALIDATION.md).
        Assert.True((exit - new Double3(0, 0, 1)).Length() < 2e-6, $"h = {h}: leaves at {exit}");
        // n r × t is conserved along a ray in a radial medium: entering at P along ẑ and leaving at ẑ (n = 1 at both),
        // ẑ × e = P × ẑ, whose outgoing solution is e = −P. The surface refracts the path's tangent there (not the
        // sub-chord it was found on, which is ~1e-3 rad off); measured |e + P| ≤ 5e-8 (docs/VALIDATION.md).
        Double3 e = r.Transport.Final.Direction, entry = r.Interfaces[0].Position;
        Assert.True((e + entry).Length() < 1e-6, $"h = {h}: leaves along {e}, expected {-entry}");
    }

    [Fact]
    public void AFlatFacedSelfocRodMeshImagesWithPeriodTwoPiOverRootA()
    {
        // n(r) = n₀(1 − A r²/2) about the z axis, A = 0.25: paraxial rays are x(z) = x₀ cos(√A z), period 2π/√A = 4π.
        // A rod of half that length (a box mesh from z = 0 to 2π) turns a ray entering at x₀ parallel to the axis into
        // one leaving at −x₀ parallel to it; both faces are met at normal incidence, so they do not deflect it.
        const double X0 = 0.005, Length = 2 * Math.PI;
        string obj = BoxObj(0.5, Length);
        const string Scene = """
            { "format": "xprimeray-scene/1",
              "fields": [ { "name": "selfoc", "shape": "BoxVolume", "curve": "Expression", "n": "1.5*(1 - 0.125*(x^2 + y^2))", "rOuter": 4,
                            "transform": { "position": [0, 0, 3.14159] } } ],
              "meshes": { "rod": { "file": "rod.obj" } },
              "materials": { "selfoc": { "type": "dielectric", "interior": "selfoc" } },
              "objects": [ { "type": "mesh", "mesh": "rod", "material": "selfoc" } ],
              "render": { "integrator": "DOPRI5", "tolerance": 1e-12 } }
            """;
        TraceReport r = TraceIn(Scene, new Double3(X0, 0, -1), Double3.UnitZ, obj);
        Assert.Equal(2, r.Interfaces.Count);
        Assert.All(r.Interfaces, e => Assert.Equal(InterfaceEvent.Refract, e.Event));
        // Mesh vertices are single precision: the far face lies at (float)2π.
        Assert.Equal((float)Length, r.Interfaces[1].Position.Z, 9);
        // The profile's anharmonic part shifts the period by O(A x₀²) = 6e-6 relative, i.e. x by ≲ x₀·π·A·x₀² ≈ 1e-7.
        Assert.True(Math.Abs(r.Interfaces[1].Position.X + X0) < 2e-7, $"leaves at x = {r.Interfaces[1].Position.X:E6}, expected {-X0}");
        Assert.True(Math.Abs(r.Transport.Final.Direction.X) < 1e-6, $"leaves along {r.Transport.Final.Direction}");
    }

    /// <summary>A box |x|, |y| ≤ <paramref name="half"/>, 0 ≤ z ≤ <paramref name="length"/>, triangles counter-clockwise seen from outside.</summary>
    private static string BoxObj(double half, double length)
    {
        var inv = System.Globalization.CultureInfo.InvariantCulture;
        var sb = new System.Text.StringBuilder();
        foreach (double z in new[] { 0.0, length })
            foreach (var (x, y) in new[] { (-half, -half), (half, -half), (half, half), (-half, half) })
                sb.Append(inv, $"v {x} {y} {z}\n");
        // 1-4: z = 0 face (−x−y, +x−y, +x+y, −x+y); 5-8: z = length.
        int[][] faces =
        [
            [1, 3, 2], [1, 4, 3], // z = 0, normal −z
            [5, 6, 7], [5, 7, 8], // z = L, normal +z
            [1, 2, 6], [1, 6, 5], // y = −h
            [2, 3, 7], [2, 7, 6], // x = +h
            [3, 4, 8], [3, 8, 7], // y = +h
            [4, 1, 5], [4, 5, 8], // x = −h
        ];
        foreach (int[] f in faces) sb.Append(inv, $"f {f[0]} {f[1]} {f[2]}\n");
        return sb.ToString();
    }
}
