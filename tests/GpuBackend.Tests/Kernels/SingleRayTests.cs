using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Kernels;

/// <summary>
/// Single rays traced by the kernel on the device against the CPU's own <c>trace</c> path
/// (<see cref="GeodesicTransport{TMetric, TIntegrator}.AdvanceScene{TSink}(RayState3, ref TSink)"/> with the SIMD state), to
/// 1e-9 relative as the issue asks (measured: 0 on the CPU accelerator, where both run the same IEEE operations), in curved
/// space (Kerr a = 0.9) and flat space (Minkowski), where the straight line itself is the oracle too.
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class SingleRayTests(SharedDevice shared)
{
    private const double Relative = 1e-9;

    [Fact]
    public void KerrRaysMatchTheCpuTrace()
    {
        SceneDescription scene = Scenes.Load("kerr-disk", 16, 12);
        var frame = Flatten<KerrSchildMetric>(scene);
        RayOutcome[] device = RunOnDevice(frame, 16 * 12);
        var cpu = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(frame.Transport.Metric, frame.Transport.Settings,
            frame.Transport.Launch, frame.Transport.Disk, frame.Transport.Placement);
        var camera = new PinholeCamera(scene.Camera);
        int disk = 0, escaped = 0;
        for (int p = 0; p < device.Length; p++)
        {
            var sink = new Cap(frame.MaxSegmentsPerRay);
            TransportResult r = cpu.AdvanceScene(camera.GenerateRay(p % 16, p / 16, 0.5, 0.5), ref sink).Transport;
            AssertClose(in r, in device[p], p);
            if (r.HitDisk) disk++;
            if (r.Termination == TerminationCode.Escaped) escaped++;
        }
        // The set covers both ends a Kerr ray shades by (the disk and the sky), not only one kind of ray.
        Assert.True(disk > 0 && escaped > 0, $"disk {disk}, escaped {escaped}");
    }

    [Fact]
    public void FlatRaysAreStraightAndMatchTheCpuTrace()
    {
        SceneDescription scene = Scenes.Load("kerr-disk", 8, 6);
        scene = scene with { Metric = scene.Metric! with { Kind = MetricKind.Minkowski, Disk = null } };
        var frame = Flatten<MinkowskiMetric>(scene);
        RayOutcome[] device = RunOnDevice(frame, 8 * 6);
        var cpu = new GeodesicTransport<MinkowskiMetric, DormandPrince5<RayState4>>(frame.Transport.Metric, frame.Transport.Settings,
            frame.Transport.Launch, frame.Transport.Disk, frame.Transport.Placement);
        var camera = new PinholeCamera(scene.Camera);
        double escape = scene.Metric.EscapeRadius;
        for (int p = 0; p < device.Length; p++)
        {
            RayState3 start = camera.GenerateRay(p % 8, p / 8, 0.5, 0.5);
            var sink = new Cap(frame.MaxSegmentsPerRay);
            TransportResult r = cpu.AdvanceScene(start, ref sink).Transport;
            AssertClose(in r, in device[p], p);
            // Oracle: the straight line o + t·d. The ray ends at the end of the first step beyond the escape sphere, on that line.
            Assert.Equal((byte)TerminationCode.Escaped, device[p].Termination);
            Double3 o = start.Position, d = start.Direction, q = device[p].FinalPosition - o;
            Assert.True(Distance(q, d * Double3.Dot(q, d)) <= 1e-9 * escape, $"ray {p}: ended off the straight line");
            Assert.True(device[p].FinalPosition.Length() >= escape * (1 - 1e-12), $"ray {p}: stopped inside the escape sphere");
            Assert.True(Distance(d, device[p].FinalDirection) <= 1e-9, $"ray {p}: turned in flat space");
        }
    }

    private static double Distance(Double3 a, Double3 b) => (a - b).Length();

    private static void AssertClose(in TransportResult cpu, in RayOutcome gpu, int ray)
    {
        Assert.Equal((byte)cpu.Termination, gpu.Termination);
        Assert.Equal(cpu.HitDisk, gpu.HitDisk != 0);
        Assert.Equal(cpu.Steps, gpu.Steps);
        Assert.Equal(cpu.Segments, gpu.Segments);
        double scale = 1 + cpu.Final.Position.Length();
        Assert.True(Distance(cpu.Final.Position, gpu.FinalPosition) <= Relative * scale, $"ray {ray}: end point differs");
        Assert.True(Distance(cpu.Final.Direction, gpu.FinalDirection) <= Relative, $"ray {ray}: end direction differs");
        Assert.True(Math.Abs(cpu.Final.PathLength - gpu.PathLength) <= Relative * (1 + cpu.Final.PathLength), $"ray {ray}: path length differs");
        if (double.IsNaN(cpu.FrequencyRatio)) Assert.True(double.IsNaN(gpu.FrequencyRatio));
        else Assert.True(Math.Abs(cpu.FrequencyRatio - gpu.FrequencyRatio) <= Relative * Math.Abs(cpu.FrequencyRatio), $"ray {ray}: g differs");
    }

    private static GeodesicFrame<TMetric, ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>> Flatten<TMetric>(SceneDescription scene)
        where TMetric : unmanaged, IMetricField
    {
        var grab = new Grab<TMetric>();
        GeodesicFrameBuilder.Build(SnapshotBuilder.Build(scene, new RenderStats()), 0, 1, 1 << 16, grab);
        return grab.Frame;
    }

    private RayOutcome[] RunOnDevice<TMetric>(GeodesicFrame<TMetric, ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>> frame, int rays)
        where TMetric : unmanaged, IMetricField
    {
        Accelerator a = shared.Device.Accelerator;
        var kernel = a.LoadAutoGroupedStreamKernel<Index1D, ArrayView<GeodesicFrame<TMetric, ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>>>,
            ArrayView<RayOutcome>, long>(GeodesicKernel<TMetric, ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>>.Trace);
        using var frameBuffer = a.Allocate1D(new[] { frame });
        using var outcomes = a.Allocate1D<RayOutcome>(rays);
        kernel(rays, frameBuffer.View, outcomes.View, 0);
        a.Synchronize();
        return outcomes.GetAsArray1D();
    }

    private sealed class Grab<TMetric> : IGeodesicFrameConsumer where TMetric : struct, IMetricField
    {
        public GeodesicFrame<TMetric, ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>> Frame;

        public void Run<TM, TI>(GeodesicFrame<TM, TI> frame) where TM : struct, IMetricField where TI : struct, IIntegrator<RayState4> =>
            Frame = (GeodesicFrame<TMetric, ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>>)(object)frame;
    }

    private struct Cap(int cap) : ISegmentSink
    {
        private int _n;
        public bool Accept(in RaySeg segment) => ++_n < cap;
    }
}
