using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity.Wormholes;

/// <summary>
/// Scenes of two universes through the shared frame pipeline: universe 0 holds the camera and mouth A at its origin, universe 1
/// holds mouth B at its origin and a scene of its own.
/// </summary>
public class AtlasRenderTests
{
    private readonly ITestOutputHelper _out;
    public AtlasRenderTests(ITestOutputHelper output) { _out = output; }

    private const double CameraDistance = 8;
    private static readonly Double3 NearSky = new(0.8, 0.2, 0.1), FarSky = new(0.1, 0.3, 0.9);

    private static SceneDescription Scene(Double3 nearSky, Double3 farSky, params PrimitiveDesc[] farObjects) => new()
    {
        Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0, 0, CameraDistance)), FovYDegrees = 40, Width = 41, Height = 41 },
        Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = nearSky },
        Atlas = new AtlasDesc
        {
            Universes = [new SceneDescription { Name = "far", Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = farSky }, Primitives = farObjects }],
            Wormholes = [new WormholeDesc { Rho = 1, HalfLength = 0.4, FlareWidth = 1.5, A = new MouthDesc(), B = new MouthDesc { Universe = 1 } }],
        },
    };

    [Fact]
    public void FarSkyDiskHasTheAngularRadiusOfTheThroat()
    {
        // Outside the mouth space is exactly flat, so a camera ray at angle α from the mouth's centre has impact parameter
        // b = D sin α, and it reaches the far universe iff b < ρ: the far sky fills the disk α < asin(ρ/D) exactly.
        SceneSnapshot snapshot = SnapshotBuilder.Build(Scene(NearSky, FarSky));
        FilmBuffer film = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 2 }, new RenderStats());
        var camera = new PinholeCamera(snapshot.Camera);
        double edge = Math.Asin(1 / CameraDistance);
        int far = 0, checkedPixels = 0;
        for (int py = 0; py < 41; py++)
        for (int px = 0; px < 41; px++)
        {
            int pixel = py * 41 + px;
            Assert.Equal((byte)TerminationCode.Escaped, film.Termination[pixel]);
            double alpha = Math.Acos(-camera.GenerateRay(px, py, 0.5, 0.5).Direction.Z);
            // Rays within 1e-3 rad of the edge have b within 0.008 of ρ: they wind round the throat's circular orbit, and
            // which side they end on is decided there, not by the edge.
            if (Math.Abs(alpha - edge) < 1e-3) continue;
            checkedPixels++;
            int universe = alpha < edge ? 1 : 0;
            Assert.Equal(universe, film.Universe[pixel]);
            Double3 sky = universe == 1 ? FarSky : NearSky;
            Assert.Equal((float)sky.X, film.Radiance[3 * pixel]);
            far += universe;
        }
        _out.WriteLine($"{far} far-sky pixels of {checkedPixels} checked; edge at α = {edge:R} rad");
        Assert.True(far > 100, "the disk spans many pixels");
    }

    [Fact]
    public void IdenticalSkiesOnBothSidesGiveAUniformImage()
    {
        // The seam test: wherever a ray ends, it sees the same colour, so any pixel that differs is a transport failure.
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(Scene(NearSky, NearSky)), new RenderOptions { Threads = 2 }, new RenderStats());
        for (int i = 0; i < 41 * 41; i++)
            Assert.True(film.Radiance[3 * i] == (float)NearSky.X && film.Radiance[3 * i + 1] == (float)NearSky.Y && film.Radiance[3 * i + 2] == (float)NearSky.Z, $"pixel {i}");
    }

    [Fact]
    public void ObjectsInTheFarUniverseAreSeenThroughTheThroatAndShadedThere()
    {
        // A sphere on mouth B's axis, 6 out: the central ray (b = 0) passes the throat radially and meets it head on.
        var ball = new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0, 0, 6), default, new Double3(1, 1, 1)) };
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(Scene(NearSky, FarSky, ball)), new RenderOptions { Threads = 2 }, new RenderStats());
        int centre = 20 * 41 + 20;
        Assert.Equal((byte)TerminationCode.Hit, film.Termination[centre]);
        Assert.Equal(1, film.Universe[centre]);
        Assert.Equal(0, film.InstanceId[centre]);
        // Path: 8 − R_m straight, the embedded radial run R_m − ρ in each half of the ball (the cylinder adds none), then
        // 6 − 1 − R_m in the far universe: (8 − 1.75) + 2·0.75 + (5 − 1.75) = 11. The film stores it as a float: 4 places.
        Assert.Equal(11.0, film.HitDistance[centre], 4);
        // A corner sees the near sky.
        Assert.Equal(0, film.Universe[0]);
        Assert.Equal((float)NearSky.X, film.Radiance[0]);
    }

    [Fact]
    public void AnotherGeometryProviderIsRefusedForAnAtlas()
    {
        // A host's provider (Godot physics) knows only the main scene's objects, not the other universes'.
        SceneSnapshot snapshot = SnapshotBuilder.Build(Scene(NearSky, FarSky));
        var e = Assert.Throws<ArgumentException>(() => BandRenderers.Create(snapshot, new XPrimeRay.RendererCore.Geometry.BVHGeometryQueryProvider(snapshot), new FilmBuffer(41, 41), 1000));
        Assert.Contains("Core backend", e.Message);
    }
}
