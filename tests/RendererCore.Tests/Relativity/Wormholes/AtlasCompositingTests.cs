using System;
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
/// Throat compositing (<see cref="ThroatComposite"/>, <c>atlas.compositing: film</c>) against per-ray continuation, on a
/// far side whose only content is its sky: the sky is at infinity, so the film's one loss (parallax across the mouth)
/// vanishes and what is left is the film's interpolation and the tabled passage.
/// </summary>
public class AtlasCompositingTests
{
    private readonly ITestOutputHelper _out;
    public AtlasCompositingTests(ITestOutputHelper output) { _out = output; }

    private const int Size = 41;

    private static SceneDescription Scene(BackgroundDesc nearSky, BackgroundDesc farSky, AtlasCompositing compositing) => new()
    {
        Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0, 0, 8)), FovYDegrees = 40, Width = Size, Height = Size },
        Background = nearSky,
        Atlas = new AtlasDesc
        {
            Universes = [new SceneDescription { Name = "far", Background = farSky }],
            Wormholes = [new WormholeDesc { Rho = 1, HalfLength = 0.4, FlareWidth = 1.5, A = new MouthDesc(),
                B = new MouthDesc { Universe = 1, Placement = Affine3.FromTrs(new Double3(3, 1, -2), new Double3(20, -35, 10), Double3.One), Scale = 0.7 } }],
            Compositing = compositing,
        },
    };

    private static FilmBuffer Render(SceneDescription scene) =>
        FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 2 }, new RenderStats());

    [Fact]
    public void IdenticalUniformSkiesGiveAUniformImageWhenComposited()
    {
        // The seam test through the film: a constant film interpolates to the constant, bit for bit.
        var sky = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = new Double3(0.8, 0.2, 0.1) };
        FilmBuffer film = Render(Scene(sky, sky, AtlasCompositing.Film));
        int composited = 0;
        for (int i = 0; i < Size * Size; i++)
        {
            Assert.True(film.Radiance[3 * i] == 0.8f && film.Radiance[3 * i + 1] == 0.2f && film.Radiance[3 * i + 2] == 0.1f, $"pixel {i}");
            if (film.Termination[i] == (byte)TerminationCode.Composited) { composited++; Assert.Equal(1, film.Universe[i]); }
        }
        Assert.True(composited > 100, $"only {composited} pixels looked through the throat");
    }

    [Fact]
    public void CompositedFarSkyMatchesPerRayContinuation()
    {
        var near = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = new Double3(0.1, 0.1, 0.1) };
        var far = new BackgroundDesc { Kind = BackgroundKind.Gradient, Top = new Double3(0.9, 0.6, 0.1), Color = new Double3(0.4, 0.4, 0.4), Bottom = new Double3(0.05, 0.2, 0.9) };
        FilmBuffer perRay = Render(Scene(near, far, AtlasCompositing.PerRay)), composited = Render(Scene(near, far, AtlasCompositing.Film));
        double worst = 0;
        int through = 0;
        for (int i = 0; i < Size * Size; i++)
        {
            bool crossed = perRay.Universe[i] == 1;
            Assert.Equal(crossed, composited.Termination[i] == (byte)TerminationCode.Composited);
            if (!crossed) { Assert.Equal(perRay.Radiance[3 * i], composited.Radiance[3 * i]); continue; }
            through++;
            for (int c = 0; c < 3; c++) worst = Math.Max(worst, Math.Abs(perRay.Radiance[3 * i + c] - composited.Radiance[3 * i + c]));
        }
        _out.WriteLine($"{through} pixels through the throat; worst |Δ| = {worst:E2}");
        // The gradient changes by at most ~0.85 per radian of direction; the tabled passage leaves within 3e-4 rad of the
        // integrated ray (ThroatDeflectionTests) and the 512 × 256 film's bilinear interpolation of a smooth sky errs by
        // ~(0.012 rad)² × curvature. Measured 3.9e-4; bound 2e-3, a tenth of what a one-pixel film offset gives.
        Assert.True(through > 100, $"only {through} pixels looked through the throat");
        Assert.True(worst < 2e-3, $"composited radiance off by {worst:E2}");
    }

    /// <summary>
    /// Every stage of an atlas render (universe snapshots, far-mouth films, throat tables, the frame) honours the render's
    /// thread count, and none depends on it: one thread and three give the same bytes, composited and per ray.
    /// </summary>
    [Theory]
    [InlineData(AtlasCompositing.Film)]
    [InlineData(AtlasCompositing.PerRay)]
    public void OneThreadRenderIsByteIdenticalToThreeThreads(AtlasCompositing compositing)
    {
        var near = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = new Double3(0.1, 0.1, 0.1) };
        var far = new BackgroundDesc { Kind = BackgroundKind.Gradient, Top = new Double3(0.9, 0.6, 0.1), Color = new Double3(0.4, 0.4, 0.4), Bottom = new Double3(0.05, 0.2, 0.9) };
        SceneDescription scene = Scene(near, far, compositing);
        // Something on the far side for the film to see, and a small film so the test stays cheap.
        var ball = new PrimitiveDesc { Path = "farBall", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(3, 1, -6), default, new Double3(1.5, 1.5, 1.5)) };
        scene = scene with { Atlas = scene.Atlas! with { Universes = [scene.Atlas.Universes[0] with { Primitives = [ball] }], FilmWidth = compositing == AtlasCompositing.Film ? 96 : 512, FilmHeight = compositing == AtlasCompositing.Film ? 48 : 256 } };
        FilmBuffer Render(int threads) => FrameRenderer.Render(SnapshotBuilder.Build(scene, null, threads), new RenderOptions { Threads = threads }, new RenderStats());
        FilmBuffer one = Render(1), three = Render(3);
        Assert.Equal(one.Radiance, three.Radiance);
        Assert.Equal(one.Termination, three.Termination);
        Assert.Equal(one.Universe, three.Universe);
    }
}
