using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Gordon;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using CpuGordonMetric = XPrimeRay.RendererCore.Relativity.Gordon.GordonMetric<XPrimeRay.RendererCore.Fields.FieldSystem,
    XPrimeRay.RendererCore.Relativity.Gordon.MediumVelocityField, XPrimeRay.RendererCore.Transport.FieldVolumes>;

namespace XPrimeRay.GpuBackend.Tests.Gordon;

/// <summary>
/// Single rays of the bundled gordon-flow scene (a rotating GRIN sphere whose flow drags light) traced by the Gordon kernel
/// on the device against the CPU's own transport: the one its <see cref="TransportSelector"/> picks (SIMD DOPRI5 over the
/// snapshot's <see cref="RendererCore.Fields.FieldSystem"/> and <see cref="RendererCore.Relativity.Gordon.MediumVelocityField"/>),
/// recorded by the CPU's <see cref="ChainSink{TStart}"/>. Every field of the result (by reflection) and every segment and
/// segment-start state of the chain agree to 1e-9 relative as the issue asks; on the CPU accelerator, where both run the
/// same IL through the same JIT, bit for bit (measured: 0). Rays through the lens are the curved case, the rest cross flat
/// space in straight runs between media boxes and must come out undeflected.
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class GordonSingleRayTests(SharedDevice shared)
{
    private const int W = 8, H = 6, Slots = 512;

    [Fact]
    public void CurvedAndFlatRaysMatchTheCpuTrace()
    {
        SceneSnapshot snapshot = SnapshotBuilder.Build(Scenes.Load("gordon-flow", W, H), new RenderStats());
        var pick = new Pick();
        TransportSelector.Run(snapshot, pick);
        GeodesicTransport<CpuGordonMetric, DormandPrince5<RayState4>> transport = pick.Transport ?? throw new InvalidOperationException("not the Gordon transport");

        int rays = W * H;
        Accelerator a = shared.Device.Accelerator;
        using var owner = new DeviceBuffers();
        GordonFrame frame = GordonFrameBuilder.Build(a, snapshot, in transport, 1 << 16, owner);
        frame.Samples = 1;
        int[] order = new int[rays];
        for (int i = 0; i < rays; i++) order[i] = i;
        GordonKernel.Launch kernel = GordonKernel.On(shared.Device);
        using var rayBuffer = a.Allocate1D(order);
        using var results = a.Allocate1D<RayOutcome>(rays);
        using var segments = a.Allocate1D<RaySeg>((long)rays * Slots);
        using var starts = a.Allocate1D<GeodesicSegmentStart>((long)rays * Slots);
        using var steps = a.Allocate1D<int>((long)rays * Slots);
        kernel(rays, frame, rayBuffer.View, new DeviceChains<GeodesicSegmentStart> { Segments = segments.View, Starts = starts.View, Steps = steps.View }, Slots, results.View);
        a.Synchronize();
        RayOutcome[] outcomes = results.GetAsArray1D();
        RaySeg[] deviceSegments = segments.GetAsArray1D();
        GeodesicSegmentStart[] deviceStarts = starts.GetAsArray1D();

        var camera = new PinholeCamera(snapshot.Camera);
        int bent = 0, straight = 0;
        for (int p = 0; p < rays; p++)
        {
            RayState3 start = camera.GenerateRay(p % W, p / W, 0.5, 0.5);
            var buffer = new SegmentChainBuffer<GeodesicSegmentStart>();
            var sink = new ChainSink<GeodesicSegmentStart>(buffer, 1 << 16);
            TransportResult cpu = transport.Advance(start, ref sink, ref sink);
            var gpu = outcomes[p].ToTransportResult();
            AssertSame(cpu, gpu, $"ray {p}");
            Assert.True(gpu.Segments <= Slots, $"ray {p}: {gpu.Segments} segments, more than the {Slots} slots");
            Assert.Equal(buffer.Count, gpu.Segments);
            ReadOnlySpan<RaySeg> cpuChain = buffer.Slice(0, buffer.Count);
            ReadOnlySpan<GeodesicSegmentStart> cpuStarts = buffer.Starts(0, buffer.Count);
            for (int j = 0; j < cpuChain.Length; j++)
            {
                AssertSame(cpuChain[j], deviceSegments[p * Slots + j], $"ray {p} segment {j}");
                AssertSame(cpuStarts[j], deviceStarts[p * Slots + j], $"ray {p} start {j}");
            }
            double turn = (gpu.Final.Direction - start.Direction).Length();
            if (turn > 1e-6) { bent++; continue; }
            // Missed the medium: the straight line is the oracle. The end lies on it; the final direction is the transport's central
            // difference of the embedding with ε = 1e-6·(1 + |x|), whose rounding is ~1e-16/1e-6 = 1e-10 (measured 1.8e-11 on ray 0).
            straight++;
            Double3 q = gpu.Final.Position - start.Position;
            Assert.True((q - start.Direction * Double3.Dot(q, start.Direction)).Length() <= 1e-12 * (1 + q.Length()), $"ray {p} ended off its straight line");
            Assert.True(turn <= 1e-9, $"ray {p} turned by {turn:G3} in flat space");
        }
        Assert.True(bent > rays / 20, $"only {bent} of {rays} rays were bent by the medium");
        Assert.True(straight > rays / 20, $"only {straight} of {rays} rays missed the medium");
    }

    /// <summary>Takes the CPU's Gordon transport out of the selector.</summary>
    private sealed class Pick : ITransportConsumer
    {
        public GeodesicTransport<CpuGordonMetric, DormandPrince5<RayState4>>? Transport;

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            if (transport is GeodesicTransport<CpuGordonMetric, DormandPrince5<RayState4>> t) Transport = t;
        }
    }

    private void AssertSame(object cpu, object gpu, string where) => FieldAgreement.Assert(shared.Device, cpu, gpu, where);
}
