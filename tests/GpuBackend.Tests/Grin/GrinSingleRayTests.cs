using System;
using System.Collections.Generic;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Grin;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Grin;

/// <summary>
/// Single GRIN rays traced by the kernel on the device against the CPU's own transport
/// (<see cref="GrinRayTransport{TField, TIntegrator}"/> over the snapshot's <see cref="FieldSystem"/>, recorded by the CPU's
/// <see cref="ChainSink{TStart}"/>): every field of the result (by reflection, so a field the transport starts setting cannot
/// be lost on the way back) and every segment of the chain, to 1e-9 relative as the issue asks. Measured: 0 (bit-identical)
/// on the CPU accelerator, where both run the same IL through the same JIT. Curved space: the default scene's Luneburg
/// lens and fish-eye (index jumps included); flat space: the same scene without fields, where the straight line itself is
/// the oracle too.
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class GrinSingleRayTests(SharedDevice shared)
{
    private const int W = 16, H = 12;

    [Fact]
    public void CurvedRaysMatchTheCpuTrace()
    {
        SceneDescription scene = Scenes.Load("default", W, H);
        int bent = 0;
        foreach ((TransportResult cpu, _, TransportResult gpu, _, _) in Compare<DormandPrince5<GrinState>>(scene))
            if (cpu.Steps > cpu.Segments) bent++;
        Assert.True(bent > W * H / 10, $"only {bent} rays were integrated through a field");
    }

    [Fact]
    public void FixedStepIntegratorsMatchTheCpuTrace()
    {
        SceneDescription scene = Scenes.Load("luneburg", 8, 6);
        Compare<RungeKutta4<GrinState>>(scene);
        Compare<StormerVerlet<GrinState>>(scene);
    }

    [Fact]
    public void FlatRaysAreStraightAndMatchTheCpuTrace()
    {
        SceneDescription scene = Scenes.Load("default", W, H);
        scene = scene with { Fields = [] };
        foreach ((TransportResult cpu, _, TransportResult gpu, RaySeg[] chain, RayState3 start) in Compare<DormandPrince5<GrinState>>(scene))
        {
            Assert.Equal(TerminationCode.Escaped, gpu.Termination);
            Double3 o = start.Position, d = start.Direction, q = gpu.Final.Position - o;
            Assert.True((q - d * Double3.Dot(q, d)).Length() <= 1e-12 * (1 + q.Length()), "ended off the straight line");
            Assert.True((gpu.Final.Direction - d).Length() <= 1e-15, "turned in flat space");
            Assert.All(chain, s => Assert.Equal(0, s.RadiusBound));
        }
    }

    private List<(TransportResult Cpu, RaySeg[] CpuChain, TransportResult Gpu, RaySeg[] GpuChain, RayState3 Start)> Compare<TIntegrator>(SceneDescription scene)
        where TIntegrator : unmanaged, IIntegrator<GrinState>
    {
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene, new RenderStats());
        var transport = new GrinRayTransport<FieldSystem, TIntegrator>(snapshot.FieldSystem, TransportSettings.From(snapshot.Render), FieldVolumes.Of(snapshot));
        int rays = snapshot.Camera.Width * snapshot.Camera.Height, slots = 4096;
        Accelerator a = shared.Device.Accelerator;
        using var owner = new DeviceBuffers();
        GrinFrame frame = GrinFrameBuilder.Build(a, snapshot, in transport, 1 << 16, owner);
        frame.Samples = 1;
        int[] order = new int[rays];
        for (int i = 0; i < rays; i++) order[i] = i;
        var kernel = a.LoadAutoGroupedStreamKernel<Index1D, GrinFrame, ArrayView<int>, DeviceChains<RayState3>, int, ArrayView<GrinOutcome>>(GrinKernel<TIntegrator>.Trace);
        using var rayBuffer = a.Allocate1D(order);
        using var results = a.Allocate1D<GrinOutcome>(rays);
        using var segments = a.Allocate1D<RaySeg>((long)rays * slots);
        using var starts = a.Allocate1D<RayState3>((long)rays * slots);
        using var steps = a.Allocate1D<int>((long)rays * slots);
        kernel(rays, frame, rayBuffer.View, new DeviceChains<RayState3> { Segments = segments.View, Starts = starts.View, Steps = steps.View }, slots, results.View);
        a.Synchronize();
        GrinOutcome[] outcomes = results.GetAsArray1D();
        RaySeg[] deviceSegments = segments.GetAsArray1D();

        var camera = new PinholeCamera(snapshot.Camera);
        var found = new List<(TransportResult, RaySeg[], TransportResult, RaySeg[], RayState3)>();
        for (int p = 0; p < rays; p++)
        {
            RayState3 start = camera.GenerateRay(p % frame.Width, p / frame.Width, 0.5, 0.5);
            var buffer = new SegmentChainBuffer<RayState3>();
            var sink = new ChainSink<RayState3>(buffer, 1 << 16);
            TransportResult cpu = transport.Advance(start, ref sink, ref sink);
            var gpu = outcomes[p].ToTransportResult();
            AssertSame(cpu, gpu, $"ray {p}");
            RaySeg[] cpuChain = buffer.Slice(0, buffer.Count).ToArray(), gpuChain = deviceSegments.AsSpan(p * slots, gpu.Segments).ToArray();
            Assert.True(gpu.Segments <= slots);
            for (int j = 0; j < cpuChain.Length; j++) AssertSame(cpuChain[j], gpuChain[j], $"ray {p} segment {j}");
            found.Add((cpu, cpuChain, gpu, gpuChain, start));
        }
        return found;
    }

    private void AssertSame(object cpu, object gpu, string where) => FieldAgreement.Assert(shared.Device, cpu, gpu, where);
}
