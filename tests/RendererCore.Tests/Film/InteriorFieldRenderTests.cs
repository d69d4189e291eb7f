using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Film;

/// <summary>
/// Dielectrics filled by a field (<see cref="MaterialDesc.InteriorField"/>) in rendered frames: uniform n equals the
/// homogeneous glass of that index, and a Luneburg ball (no jump at its rim) equals the bare Luneburg field.
/// </summary>
public class InteriorFieldRenderTests
{
    private readonly ITestOutputHelper _out;
    public InteriorFieldRenderTests(ITestOutputHelper output) { _out = output; }

    private static readonly BackgroundDesc Sky = new() { Kind = BackgroundKind.Gradient, Top = new Double3(0.9, 0.6, 0.2), Bottom = new Double3(0.1, 0.3, 0.8) };

    private static SceneDescription Scene(MaterialDesc ball, FieldSourceDesc[] fields, bool withBall = true) => new()
    {
        Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0.15, 0.1, 4)), FovYDegrees = 35, Width = 40, Height = 30 },
        Fields = fields,
        Primitives = withBall
            ? [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, MaterialIndex = 1 },
               new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 2, WorldFromLocal = Affine3.Translation(new Double3(0, -1.5, 0)) }]
            : [new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 2, WorldFromLocal = Affine3.Translation(new Double3(0, -1.5, 0)) }],
        Materials = [new MaterialDesc(), ball, new MaterialDesc { Name = "floor", CheckerColor = new Double3(0.1, 0.1, 0.1), CheckerScale = 0.5 }],
        Background = Sky,
        // No shadows: glass casts a full shadow (docs/GEOMETRY.md "Shadows"), the bare field none.
        // Footprints on (the default): a camera ray's first hit is filtered over its bundle, and so is a surface seen through
        // the glass (the bundle followed through both refractions), so the filled ball and the bare field filter alike.
        Render = new RenderSettingsDesc { Integrator = RendererCore.Integrators.IntegratorKind.DOPRI5, Tolerance = 1e-10, MaxPathDepth = 12, Shadows = false },
    };

    private static FilmBuffer Render(SceneDescription s, RenderStats stats) => FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = 2 }, stats);

    private static (double Worst, int Differing) Compare(FilmBuffer a, FilmBuffer b, double threshold)
    {
        double worst = 0;
        int differing = 0;
        for (int i = 0; i < a.Radiance.Length; i++)
        {
            double d = Math.Abs(a.Radiance[i] - b.Radiance[i]);
            worst = Math.Max(worst, d);
            if (d > threshold) differing++;
        }
        return (worst, differing);
    }

    [Fact]
    public void AUniformInteriorFieldRendersAsTheHomogeneousGlassOfItsIndex()
    {
        var glass = new MaterialDesc { Name = "glass", Kind = MaterialKind.Dielectric, Ior = 1.5 };
        // δn = 0.5 everywhere in a support (radius 1.5) that contains the unit ball: n = 1.5 inside it.
        var inside = new FieldSourceDesc { Path = "fields/inside", Curve = FieldCurveType.Linear, A = 1, B = 0, Amplitude = 0.5, ROuter = 1.5 };
        var filled = new MaterialDesc { Name = "glass", Kind = MaterialKind.Dielectric, InteriorField = inside.Path };
        var sa = new RenderStats();
        var sb = new RenderStats();
        FilmBuffer a = Render(Scene(glass, []), sa), b = Render(Scene(filled, [inside]), sb);
        var (worst, _) = Compare(a, b, 0);
        _out.WriteLine($"homogeneous vs uniform field: worst |Δ| {worst:E2}; secondary rays {sa.SecondaryRays} vs {sb.SecondaryRays}, steps {sa.Steps} vs {sb.Steps}");
        Assert.Equal(sa.SecondaryRays, sb.SecondaryRays);
        // ∇n = 0 inside: the field's transport flies straight chords between its steps, so the paths agree to rounding of
        // the hit points (~1e-15) and the pixels to the film's float rounding. Measured 0.
        Assert.True(worst < 1e-6, $"pixels differ by {worst:E2}");
        Assert.True(sb.Steps > sa.Steps, "the filled ball's rays must have gone through the field's transport (it steps)");
    }

    [Fact]
    public void ALuneburgBallRendersAsTheBareLuneburgField()
    {
        // n = √(2 − r²) meets n = 1 at the unit sphere: the glass boundary neither reflects nor bends, so a ball filled by
        // the lens shows what the lens alone shows (the same field integrated by the same DOPRI5, only cut at the surface).
        var lens = new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 1 };
        var filled = new MaterialDesc { Name = "lens", Kind = MaterialKind.Dielectric, InteriorField = lens.Path };
        var sa = new RenderStats();
        FilmBuffer a = Render(Scene(filled, [lens]), sa), b = Render(Scene(new MaterialDesc(), [lens], withBall: false), new RenderStats());
        var camera = new RendererCore.CameraModel.PinholeCamera(SnapshotBuilder.Build(Scene(filled, [lens])).Camera);
        int inner = 0, rim = 0, differing = 0, rimDiffering = 0;
        double worst = 0;
        for (int py = 0; py < a.Height; py++)
        for (int px = 0; px < a.Width; px++)
        {
            var ray = camera.GenerateRay(px, py, 0.5, 0.5);
            // Impact parameter of the camera ray about the ball's centre: it enters the ball where h < 1.
            double h = Double3.Cross(ray.Position, ray.Direction).Length();
            if (h >= 1) continue;
            int i = py * a.Width + px;
            double d = Math.Max(Math.Abs(a.Radiance[3 * i] - b.Radiance[3 * i]), Math.Max(Math.Abs(a.Radiance[3 * i + 1] - b.Radiance[3 * i + 1]), Math.Abs(a.Radiance[3 * i + 2] - b.Radiance[3 * i + 2])));
            if (h < 0.95) { inner++; worst = Math.Max(worst, d); if (d > 1e-3) differing++; }
            else { rim++; if (d > 1e-3) rimDiffering++; }
        }
        _out.WriteLine($"Luneburg ball vs bare field: {inner} pixels with h < 0.95, worst |Δ| {worst:E2}, {differing} above 1e-3; "
            + $"rim 0.95 ≤ h < 1: {rimDiffering} of {rim} differ; {sa.SecondaryRays} secondary rays; refined {a.Refinement.Refined}, budget fallbacks {a.Refinement.BudgetFallbacks}");
        Assert.True(inner > 300, "the ball must fill part of the frame");
        // Both integrate the same path at 1e-10 per step; the ball restarts each ray 1e-7 off its surface, which moves the
        // exit line by O(1e-7), far below a checker cell or the film's float rounding of a flip. Rim rays (h → 1) run
        // inside the ball within the curved-hit tolerance of its surface, where the search may take them out early
        // (docs/GEOMETRY.md); they are reported, not asserted. The checker is filtered over each scene's bundle: the bare
        // field's camera neighbours fly straight to the floor, the ball's are restarted at both its surfaces like the centre,
        // so their footprints differ by those restarts over the 0.25-px offset. Measured: inner worst 9.1e-4 with
        // footprints (4.2e-5 without: the float film and the gradient sky), 0 above 1e-3; bound 1e-3, not derived.
        Assert.Equal(0, differing);
        Assert.True(worst < 1e-3, $"inner pixels differ by {worst:E2}");
    }
}
