using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Film;

/// <summary>
/// Point lights in rendered frames against closed forms: a Lambert floor under two lamps is albedo × Σ I·cos θ / r²,
/// and a ball's shadow falls exactly where the segment from the floor point to the lamp meets the ball.
/// </summary>
public class PointLightTests
{
    private readonly ITestOutputHelper _out;
    public PointLightTests(ITestOutputHelper output) { _out = output; }

    private static readonly PointLightDesc[] Lamps =
    [
        new() { Position = new Double3(0.3, 2, -0.2), Intensity = 3, Color = new Double3(1, 0.5, 0.25) },
        new() { Position = new Double3(-1.5, 1, 0.8), Intensity = 0.7 },
    ];

    private static SceneDescription Floor(PrimitiveDesc[] extra, PointLightDesc[] lamps) => new()
    {
        Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(new Double3(0, 3.5, 6), new Double3(-30, 0, 0), Double3.One), FovYDegrees = 40, Width = 48, Height = 32 },
        // The floor y = 0 (plane normal +y) and whatever stands on it; no directional light and no ambient, so every
        // floor pixel is the lamps' direct light alone.
        Primitives = [new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 0 }, .. extra],
        Materials = [new MaterialDesc { BaseColor = new Double3(0.8, 0.6, 0.4) }],
        Light = new LightDesc { Intensity = 0, Ambient = 0, Points = lamps },
        Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = default },
    };

    /// <summary>The floor point each pixel centre's camera ray meets (null when it looks above the horizon).</summary>
    private static Double3? FloorPoint(PinholeCamera camera, int px, int py)
    {
        var ray = camera.GenerateRay(px, py, 0.5, 0.5);
        if (ray.Direction.Y >= -1e-9) return null;
        double t = -ray.Position.Y / ray.Direction.Y;
        return ray.Position + ray.Direction * t;
    }

    private static Double3 Pixel(FilmBuffer film, int i) => new(film.Radiance[3 * i], film.Radiance[3 * i + 1], film.Radiance[3 * i + 2]);

    [Fact]
    public void AFloorUnderTwoLampsReceivesTheirInverseSquareSum()
    {
        SceneSnapshot snapshot = SnapshotBuilder.Build(Floor([], Lamps));
        FilmBuffer film = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 2 }, new RenderStats());
        var camera = new PinholeCamera(snapshot.Camera);
        double worst = 0;
        int floor = 0;
        for (int py = 0; py < film.Height; py++)
        for (int px = 0; px < film.Width; px++)
        {
            if (FloorPoint(camera, px, py) is not { } x) continue;
            floor++;
            Double3 e = default;
            foreach (PointLightDesc l in Lamps)
            {
                Double3 toLight = l.Position - x;
                double r = toLight.Length();
                e += l.Color * (l.Intensity * (toLight.Y / r) / (r * r));
            }
            var expected = Double3.Mul(new Double3(0.8, 0.6, 0.4), e);
            Double3 actual = Pixel(film, py * film.Width + px);
            worst = Math.Max(worst, (actual - expected).MaxAbsComponent() / Math.Max(1e-3, expected.MaxAbsComponent()));
        }
        _out.WriteLine($"{floor} floor pixels, worst relative error {worst:E2}");
        Assert.True(floor > 500);
        // The film stores floats (relative rounding 6e-8) and the hit point is exact to the plane's 1e-9 band, which moves
        // 1/r² by less than that at r ≥ 1. Measured 5.7e-8.
        Assert.True(worst < 1e-6, $"floor radiance off by {worst:E2} (relative)");
    }

    [Fact]
    public void ARangedLampFadesAsGodotsOmniLight()
    {
        // Godot 4's omni attenuation (its scene shaders): (1 − (r/range)⁴)², clamped at 0, times r^−decay. Decay 1 with a
        // range of 3.5 from a lamp 2 above the floor: the lit disc ends at ρ = √(3.5² − 2²) ≈ 2.87, inside the frame.
        var lamp = new PointLightDesc { Position = new Double3(0, 2, 0), Intensity = 3, Range = 3.5, Decay = 1 };
        SceneSnapshot snapshot = SnapshotBuilder.Build(Floor([], [lamp]));
        FilmBuffer film = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 2 }, new RenderStats());
        var camera = new PinholeCamera(snapshot.Camera);
        double worst = 0;
        int inside = 0, beyond = 0;
        for (int py = 0; py < film.Height; py++)
        for (int px = 0; px < film.Width; px++)
        {
            if (FloorPoint(camera, px, py) is not { } x) continue;
            Double3 toLight = lamp.Position - x;
            double r = toLight.Length();
            double q = Math.Pow(r / lamp.Range, 4);
            double window = r >= lamp.Range ? 0 : (1 - q) * (1 - q);
            var expected = new Double3(0.8, 0.6, 0.4) * (lamp.Intensity * (toLight.Y / r) * window / r);
            Double3 actual = Pixel(film, py * film.Width + px);
            if (r >= lamp.Range) { beyond++; Assert.Equal(default, actual); continue; }
            inside++;
            worst = Math.Max(worst, (actual - expected).MaxAbsComponent() / Math.Max(1e-3, expected.MaxAbsComponent()));
        }
        _out.WriteLine($"{inside} floor pixels inside the range, {beyond} beyond; worst relative error {worst:E2}");
        Assert.True(inside > 200 && beyond > 100, "the frame must show the lit disc and the floor beyond its range");
        // As for the inverse-square floor: float film storage (6e-8) and the plane's 1e-9 hit band; the window's slope near
        // the rim amplifies the band's error, hence the 1e-3 floor on the denominator.
        Assert.True(worst < 1e-6, $"floor radiance off by {worst:E2} (relative)");
    }

    [Fact]
    public void ABallsShadowFallsWhereTheSegmentToTheLampMeetsIt()
    {
        // Lamp at (0, 4, 0) over a ball of radius 0.5 at (0, 2, 0): the shadow is the disc of radius 4·tan(asin(1/4)) ≈ 1.033.
        var lamp = new PointLightDesc { Position = new Double3(0, 4, 0), Intensity = 10 };
        Double3 center = new(0, 2, 0);
        const double Radius = 0.5;
        var ball = new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, MaterialIndex = 0,
            WorldFromLocal = Affine3.FromTrs(center, default, new Double3(Radius, Radius, Radius)) };
        SceneSnapshot snapshot = SnapshotBuilder.Build(Floor([ball], [lamp]));
        FilmBuffer film = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 2 }, new RenderStats());
        var camera = new PinholeCamera(snapshot.Camera);
        int shadowed = 0, lit = 0, wrong = 0;
        double edge = 4 * Math.Tan(Math.Asin(Radius / 2));
        double darkest = 0, brightest = double.PositiveInfinity;
        for (int py = 0; py < film.Height; py++)
        for (int px = 0; px < film.Width; px++)
        {
            if (FloorPoint(camera, px, py) is not { } x) continue;
            var ray = camera.GenerateRay(px, py, 0.5, 0.5);
            if (Segment.HitsSphere(ray.Position, x, center, Radius)) continue; // the camera sees the ball there
            // Geometry: the segment x → lamp passes within the radius of the centre, or not.
            double miss = Segment.Distance(x, lamp.Position, center) - Radius;
            if (Math.Abs(miss) < 1e-6) continue; // on the edge itself: either answer is right
            bool inShadow = miss < 0;
            bool dark = Pixel(film, py * film.Width + px).MaxAbsComponent() == 0;
            if (inShadow != dark) wrong++;
            double rho = Math.Sqrt(x.X * x.X + x.Z * x.Z);
            if (dark) { shadowed++; darkest = Math.Max(darkest, rho); } else { lit++; brightest = Math.Min(brightest, rho); }
        }
        _out.WriteLine($"{shadowed} shadowed, {lit} lit floor pixels; shadow edge {edge:F6} between {darkest:F6} and {brightest:F6}; {wrong} wrong");
        Assert.True(shadowed > 30 && lit > 300, "the frame must show the shadow and lit floor around it");
        // The shadow ray is the exact straight segment in vacuum, so every pixel is classified as geometry says.
        Assert.Equal(0, wrong);
        Assert.True(darkest < edge && edge < brightest);
    }

    [Fact]
    public void AnOccluderBeyondTheLampCastsNoShadow()
    {
        // A ball just above the first lamp lies on the line from many floor points through the lamp, but beyond the
        // lamp: the shadow ray stops at its closest approach to the light, so the floor is lit exactly as without it.
        Double3 center = Lamps[0].Position + new Double3(0, 0.6, 0);
        var ball = new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, MaterialIndex = 0,
            WorldFromLocal = Affine3.FromTrs(center, default, new Double3(0.3, 0.3, 0.3)) };
        SceneSnapshot with = SnapshotBuilder.Build(Floor([ball], Lamps)), without = SnapshotBuilder.Build(Floor([], Lamps));
        FilmBuffer a = FrameRenderer.Render(with, new RenderOptions { Threads = 2 }, new RenderStats());
        FilmBuffer b = FrameRenderer.Render(without, new RenderOptions { Threads = 2 }, new RenderStats());
        var camera = new PinholeCamera(with.Camera);
        int behind = 0, compared = 0;
        for (int py = 0; py < a.Height; py++)
        for (int px = 0; px < a.Width; px++)
        {
            int i = py * a.Width + px;
            if (FloorPoint(camera, px, py) is not { } x) continue;
            if (Segment.HitsSphere(camera.GenerateRay(px, py, 0.5, 0.5).Position, x, center, 0.3)) continue; // the ball in view
            compared++;
            // The line from x through the lamp, continued 10 units past it, meets the ball.
            Double3 beyond = Lamps[0].Position + (Lamps[0].Position - x).Normalized() * 10;
            if (Segment.HitsSphere(Lamps[0].Position, beyond, center, 0.3)) behind++;
            Assert.True(Pixel(b, i) == Pixel(a, i), $"pixel ({px}, {py}) at {x}: {Pixel(a, i)} with the ball, {Pixel(b, i)} without");
        }
        _out.WriteLine($"{compared} floor pixels compared, {behind} with the ball on their line beyond the lamp");
        Assert.True(behind > 50, "the ball must lie on many shadow rays' lines beyond the lamp");
    }
}

/// <summary>Closed-form segment–sphere geometry for the shadow oracle.</summary>
internal static class Segment
{
    /// <summary>Distance from <paramref name="c"/> to the segment <paramref name="a"/>–<paramref name="b"/>.</summary>
    public static double Distance(Double3 a, Double3 b, Double3 c)
    {
        Double3 ab = b - a;
        double t = Math.Clamp(Double3.Dot(c - a, ab) / ab.LengthSquared(), 0, 1);
        return (a + ab * t - c).Length();
    }

    public static bool HitsSphere(Double3 a, Double3 b, Double3 c, double r) => Distance(a, b, c) < r;
}
