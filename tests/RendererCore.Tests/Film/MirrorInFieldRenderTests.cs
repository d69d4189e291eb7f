using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Film;

/// <summary>
/// A plane mirror inside a GRIN field against the mirror-symmetric scene unfolded: where the field, the objects, the
/// light and the sky are symmetric about the mirror's plane, a ray reflected by the mirror follows the mirror image of
/// the path that would have gone on through the plane, so the frame with the mirror equals the frame without it whose
/// far side holds the mirrored objects. The reflected direction must be the path's tangent at the hit, not the chord
/// the hit was found on.
/// </summary>
public class MirrorInFieldRenderTests
{
    private readonly ITestOutputHelper _out;
    public MirrorInFieldRenderTests(ITestOutputHelper output) { _out = output; }

    private static readonly Affine3 Eye = Affine3.FromColumns(
        new Double3(Math.Cos(Math.PI / 4), 0, -Math.Sin(Math.PI / 4)), new Double3(0, 1, 0), new Double3(Math.Sin(Math.PI / 4), 0, Math.Cos(Math.PI / 4)),
        new Double3(1.7, 0.2, 1.9));

    private static PrimitiveDesc Ball(string path, double x) => new()
    {
        Path = path, Kind = PrimitiveKind.Sphere, MaterialIndex = 1, WorldFromLocal = Affine3.FromTrs(new Double3(x, 0.1, -0.7), default, new Double3(0.5, 0.5, 0.5)),
    };

    /// <summary>With <paramref name="mirror"/> the plane x = 0 is a mirror; without it the far side holds the ball's mirror image.</summary>
    private static SceneDescription Scene(bool mirror) => new()
    {
        Camera = new CameraDesc { WorldFromCamera = Eye, FovYDegrees = 50, Width = 40, Height = 30 },
        // n = 1.5 at the origin falling linearly to 1 at r = 3 (no jump): |∇n| = 1/6, symmetric about x = 0, whose plane it
        // crosses with the gradient in the plane, so reflected and unfolded paths bend alike and the chords bend off them.
        Fields = [new FieldSourceDesc { Path = "fields/lens", Amplitude = 0.5, ROuter = 3 }],
        Primitives = mirror
            ? [Ball("objects/ball", 1), new PrimitiveDesc { Path = "objects/mirror", Kind = PrimitiveKind.Plane, MaterialIndex = 2, WorldFromLocal = Affine3.RotationZ(-Math.PI / 2) },
               new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 0, WorldFromLocal = Affine3.Translation(new Double3(0, -1.5, 0)) }]
            : [Ball("objects/ball", 1), Ball("objects/image", -1),
               new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 0, WorldFromLocal = Affine3.Translation(new Double3(0, -1.5, 0)) }],
        Materials = [new MaterialDesc(), new MaterialDesc { Name = "ball", BaseColor = new Double3(0.9, 0.3, 0.1) },
            new MaterialDesc { Name = "mirror", Kind = MaterialKind.Mirror, BaseColor = new Double3(1, 1, 1) }],
        // Light straight down and a sky that varies only with height: both are their own mirror images.
        Light = new LightDesc { Direction = new Double3(0, -1, 0) },
        Background = new BackgroundDesc { Kind = BackgroundKind.Gradient, Top = new Double3(0.9, 0.6, 0.2), Bottom = new Double3(0.1, 0.3, 0.8) },
        Render = new RenderSettingsDesc { Integrator = RendererCore.Integrators.IntegratorKind.DOPRI5, Tolerance = 1e-10, Shadows = false },
    };

    [Fact]
    public void AMirrorInAFieldShowsTheMirroredSceneAsTheUnfoldedPathsSeeIt()
    {
        var sa = new RenderStats();
        FilmBuffer a = FrameRenderer.Render(SnapshotBuilder.Build(Scene(mirror: true)), new RenderOptions { Threads = 2 }, sa);
        FilmBuffer b = FrameRenderer.Render(SnapshotBuilder.Build(Scene(mirror: false)), new RenderOptions { Threads = 2 }, new RenderStats());
        double worst = 0;
        int differing = 0;
        for (int i = 0; i < a.Radiance.Length; i++)
        {
            double d = Math.Abs(a.Radiance[i] - b.Radiance[i]);
            worst = Math.Max(worst, d);
            if (d > 1e-4) differing++;
        }
        _out.WriteLine($"mirror vs unfolded: worst |Δ| {worst:E2}, {differing} of {a.Radiance.Length} channels above 1e-4; {sa.SecondaryRays} reflected rays");
        Assert.True(sa.SecondaryRays > 300, "most of the frame must look into the mirror");
        // Both frames integrate the same paths at 1e-10 per step; the mirror's rays restart 1e-7 off the plane, which
        // moves what they see by O(1e-7). Reflecting the chord the hit was found on (off the tangent by ≈ |a|·L/2) moved
        // the ball's edges by pixels: worst 0.90, 299 of 3600 channels above 1e-4. The tangent: worst 3.2e-5 (the float
        // film, the restarts). Bound 1e-4, not derived.
        Assert.True(worst < 1e-4, $"pixels differ by {worst:E2} ({differing} channels above 1e-4)");
    }
}
