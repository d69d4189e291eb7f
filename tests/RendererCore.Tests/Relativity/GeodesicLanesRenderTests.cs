using System.Runtime.Intrinsics;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The kerr-disk scene (a = 0.9, camera at 100 M, 80°, disk 6–20 M; a gradient sky, cheaper than its star field) at a small size, rendered through the
/// lane-parallel rows and through the streaming one-ray-at-a-time rows: the same film, byte for byte (oracle: the scalar
/// renderer; tolerance zero).
/// </summary>
public class GeodesicLanesRenderTests
{
    private static SceneSnapshot KerrDisk()
    {
        var position = new Double3(98.4808, 0, 17.3648);
        Double3 f = (-position).Normalized(), right = Double3.Cross(f, Double3.UnitZ).Normalized();
        return SnapshotBuilder.Build(new SceneDescription
        {
            Camera = new CameraDesc
            {
                WorldFromCamera = Affine3.FromColumns(right, Double3.Cross(right, f), -f, position), FovYDegrees = 28, Width = 12, Height = 10, SamplesPerPixel = 2,
            },
            Background = new BackgroundDesc { Kind = BackgroundKind.Gradient },
            Metric = new MetricDesc
            {
                Kind = MetricKind.Kerr, Spin = 0.9, EscapeRadius = 200, Observer = ObserverKind.Static,
                Disk = new AccretionDiskDesc { InnerRadius = 6, OuterRadius = 20, Temperature = 9000, Intensity = 1.2 },
            },
        });
    }

    [Fact]
    public void LaneRowsRenderTheStreamingRowsBytes()
    {
        Assert.Equal(Vector256.IsHardwareAccelerated || Vector512.IsHardwareAccelerated,
            GeodesicLanes.Runs<GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>>());
        SceneSnapshot s = KerrDisk();
        FilmBuffer lanes = FrameRenderer.Render(s, new RenderOptions { Threads = 1 }, new RenderStats());
        // An overlay (watching no pixel) keeps the rows on the streaming path.
        FilmBuffer streamed = FrameRenderer.Render(s, new RenderOptions { Threads = 1, Overlay = new DebugOverlayBus([]) }, new RenderStats());
        Assert.Equal(streamed.Radiance, lanes.Radiance);
        Assert.Equal(streamed.StepCount, lanes.StepCount);
        Assert.Equal(streamed.Termination, lanes.Termination);
        Assert.Contains((byte)XPrimeRay.RendererCore.Transport.TerminationCode.Hit, lanes.Termination);
    }

    /// <summary>
    /// The segment cap stops a lane ray where it stops a streamed one, although the lane rows (nothing to hit) only count
    /// their segments instead of storing them. 50 segments stop some escaping rays (the disk's rays end after 16–28) but
    /// not all: the film must hold both stopped and escaped rays, byte for byte the streaming path's.
    /// </summary>
    [Fact]
    public void TheSegmentCapStopsLaneRaysAsItStopsStreamedOnes()
    {
        SceneSnapshot s = KerrDisk();
        const int cap = 50;
        FilmBuffer lanes = FrameRenderer.Render(s, new RenderOptions { Threads = 1, MaxSegmentsPerRay = cap }, new RenderStats());
        FilmBuffer streamed = FrameRenderer.Render(s, new RenderOptions { Threads = 1, MaxSegmentsPerRay = cap, Overlay = new DebugOverlayBus([]) }, new RenderStats());
        Assert.Equal(streamed.Radiance, lanes.Radiance);
        Assert.Equal(streamed.StepCount, lanes.StepCount);
        Assert.Equal(streamed.Termination, lanes.Termination);
        Assert.Contains((byte)XPrimeRay.RendererCore.Transport.TerminationCode.Stopped, lanes.Termination);
        Assert.Contains((byte)XPrimeRay.RendererCore.Transport.TerminationCode.Escaped, lanes.Termination);
    }
}
