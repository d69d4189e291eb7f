using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Film;

public class FrameRendererTests
{
    private static SceneSnapshot LensScene(int spp, bool shadows = true) => SnapshotBuilder.Build(new SceneDescription
    {
        Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0, 0.5, 4)), Width = 48, Height = 27, SamplesPerPixel = spp },
        Fields = [new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 0.8, WorldFromLocal = Affine3.Translation(new Double3(0, 0.5, 1)) }],
        Primitives =
        [
            new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 1 },
            new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0.5, 0.4, -1), default, new Double3(0.4, 0.4, 0.4)) },
        ],
        Materials = [new MaterialDesc(), new MaterialDesc { Name = "checker", CheckerColor = new Double3(0.1, 0.1, 0.1), CheckerScale = 0.25 }],
        Render = new RenderSettingsDesc { StepLength = 0.05, Seed = 7, Shadows = shadows },
    });

    [Fact]
    public void ImageIsIndependentOfThreadsAndBandSize()
    {
        SceneSnapshot s = LensScene(spp: 3);
        FilmBuffer a = FrameRenderer.Render(s, new RenderOptions { Threads = 1, RowsPerBand = 1 }, new RenderStats());
        FilmBuffer b = FrameRenderer.Render(s, new RenderOptions { Threads = 2, RowsPerBand = 8 }, new RenderStats());
        FilmBuffer c = FrameRenderer.Render(s, new RenderOptions { Threads = 2, RowsPerBand = 27 }, new RenderStats());
        Assert.Equal(a.Radiance, b.Radiance);
        Assert.Equal(a.Radiance, c.Radiance);
        Assert.Equal(a.StepCount, c.StepCount);
        Assert.Equal(a.InstanceId, c.InstanceId);
    }

    [Fact]
    public void CountersAddUpAndAovsAgreeWithEachOther()
    {
        SceneSnapshot s = LensScene(spp: 1);
        var stats = new RenderStats();
        FilmBuffer f = FrameRenderer.Render(s, new RenderOptions { Threads = 2 }, stats);
        Assert.Equal(48 * 27, stats.Rays);
        // Shadow rays' steps are in the total but in no pixel's step count.
        Assert.Equal(f.StepCount.Sum(), stats.Steps - stats.SecondarySteps);
        Assert.True(stats.SecondarySteps > 0, "diffuse hits trace shadow rays");
        var unshadowed = new RenderStats();
        FrameRenderer.Render(LensScene(spp: 1, shadows: false), new RenderOptions { Threads = 2 }, unshadowed);
        Assert.Equal(0, unshadowed.SecondarySteps);
        int hits = f.Termination.Count(t => t == (byte)TerminationCode.Hit);
        Assert.Equal(hits, stats.Hits);
        for (int i = 0; i < f.Termination.Length; i++)
        {
            bool hit = f.Termination[i] == (byte)TerminationCode.Hit;
            Assert.Equal(hit, f.InstanceId[i] >= 0);
            Assert.Equal(hit, f.HitDistance[i] > 0);
        }
        // The bottom-left pixel looks down at the floor, instance 1 ("objects/ball" sorts before "objects/floor").
        Assert.Equal(1, f.InstanceId[(27 - 1) * 48]);
        Assert.Equal(27, f.RowsDone);
    }

    [Fact]
    public void CancellationLeavesAValidPrefix()
    {
        SceneSnapshot s = LensScene(spp: 1);
        using var cts = new System.Threading.CancellationTokenSource();
        int reports = 0;
        var progress = new SyncProgress(p => { if (++reports == 2) cts.Cancel(); });
        FilmBuffer f = FrameRenderer.Render(s, new RenderOptions { Threads = 1, RowsPerBand = 4, Cancellation = cts.Token, Progress = progress }, new RenderStats());
        Assert.Equal(8, f.RowsDone);
        FilmBuffer full = FrameRenderer.Render(s, new RenderOptions { Threads = 1 }, new RenderStats());
        Assert.Equal(full.Radiance.Take(8 * 48 * 3), f.Radiance.Take(8 * 48 * 3));
    }

    private sealed class SyncProgress(System.Action<RenderProgress> report) : System.IProgress<RenderProgress>
    {
        public void Report(RenderProgress value) => report(value);
    }
}
