using System.IO;
using System.Runtime.Intrinsics;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost.Tests.SceneFile;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Rendering;

/// <summary>
/// Bundled GRIN scenes at a small size rendered through the lane-parallel GRIN rows and through the streaming
/// one-ray-at-a-time rows (oracle: the streaming renderer; tolerance zero): the same radiance, step counts and
/// terminations, byte for byte, at one thread and at three; the stats say which rows ran in lanes.
/// </summary>
public class GrinLanesRenderTests
{
    [Theory]
    [InlineData("luneburg")]
    [InlineData("default")]
    [InlineData("eaton")]
    [InlineData("sphere-power")]
    [InlineData("mesh-lens")]
    public void LaneRowsRenderTheStreamingRowsBytes(string name)
    {
        SceneDescription scene = SceneLoading.Load(SceneFileTestSupport.RepositoryFile(Path.Combine("scenes", name + ".json")));
        scene = scene with { Camera = scene.Camera with { Width = 16, Height = 9, SamplesPerPixel = 2 } };
        SceneSnapshot s = SnapshotBuilder.Build(scene);
        var laneStats = new RenderStats();
        FilmBuffer lanes = FrameRenderer.Render(s, new RenderOptions { Threads = 1 }, laneStats);
        FilmBuffer threaded = FrameRenderer.Render(s, new RenderOptions { Threads = 3 }, new RenderStats());
        // An overlay (watching no pixel) keeps the rows on the streaming path.
        var streamStats = new RenderStats();
        FilmBuffer streamed = FrameRenderer.Render(s, new RenderOptions { Threads = 1, Overlay = new DebugOverlayBus([]) }, streamStats);
        Assert.Equal(streamed.Radiance, lanes.Radiance);
        Assert.Equal(streamed.StepCount, lanes.StepCount);
        Assert.Equal(streamed.Termination, lanes.Termination);
        Assert.Equal(lanes.Radiance, threaded.Radiance);
        Assert.Equal(0, streamStats.LaneRays);
        Assert.Equal(Vector256.IsHardwareAccelerated || Vector512.IsHardwareAccelerated ? laneStats.Rays : 0, laneStats.LaneRays);
    }

    [Fact]
    public void TheSwitchReadsOnAndOffAndRefusesAnythingElse()
    {
        Assert.True(RayLaneSwitch.Read(null));
        Assert.True(RayLaneSwitch.Read("on"));
        Assert.False(RayLaneSwitch.Read("off"));
        var e = Assert.Throws<RayLaneSwitchException>(() => RayLaneSwitch.Read("0"));
        Assert.Contains(RayLaneSwitch.Variable + "=off", e.Message);
    }
}
