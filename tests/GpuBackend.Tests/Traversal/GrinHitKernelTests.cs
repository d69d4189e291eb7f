using System;
using System.Reflection;
using System.Runtime.ExceptionServices;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Grin;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Traversal;

/// <summary>
/// <see cref="GrinHitKernel{TIntegrator}"/> (GRIN Pass-1 with each segment tested on the device as produced) against the CPU's
/// streaming Pass-2 (<see cref="RefinedFirstHitSink{TTransport, TStart, TGeometry, TInner}"/> over <see cref="BVHGeometryQueryProvider"/>
/// and the CPU's own GRIN transport), every camera ray of bundled GRIN scenes with geometry, with the scene's refinement and
/// without. Same checks and tolerance (none) as <see cref="DeviceHitKernelTests"/>.
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class GrinHitKernelTests(SharedDevice shared)
{
    private static readonly MethodInfo CompareMethod = typeof(GrinHitKernelTests).GetMethod(nameof(Compare), BindingFlags.NonPublic | BindingFlags.Static)!;

    [Theory]
    [InlineData("mesh-lens", true)]
    [InlineData("mesh-lens", false)]
    [InlineData("box-linear", false)]
    [InlineData("default", false)]
    public void DeviceHitsOfEveryCameraRayAreTheCpuStreamingPass2s(string name, bool refine)
    {
        SceneDescription scene = Scenes.Load(name, 20, 14);
        scene = scene with { Render = scene.Render with { RefineRelativeTolerance = refine ? scene.Render.RefineRelativeTolerance : 0 } };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);
        int[] counts = new int[3];
        TransportSelector.Run(snapshot, new Pick(shared.Device.Accelerator, snapshot, counts));
        Assert.True(counts[0] > 0, $"{name}: not a GRIN scene over analytic fields");
        Assert.True(counts[1] > 0, $"{name}: no device hit ({counts[0]} rays, {counts[2]} routed)");
        if (!refine) Assert.Equal(0, counts[2]);
    }

    private readonly struct Pick(Accelerator accelerator, SceneSnapshot snapshot, int[] counts) : ITransportConsumer
    {
        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            Type t = typeof(TTransport);
            if (!t.IsGenericType || t.GetGenericTypeDefinition() != typeof(GrinRayTransport<,>) || t.GetGenericArguments()[0] != typeof(FieldSystem)) return;
            try { CompareMethod.MakeGenericMethod(t.GetGenericArguments()[1]).Invoke(null, [accelerator, snapshot, transport, counts]); }
            catch (TargetInvocationException e) when (e.InnerException is { } inner) { ExceptionDispatchInfo.Capture(inner).Throw(); }
        }
    }

    private static void Compare<TIntegrator>(Accelerator accelerator, SceneSnapshot snapshot, GrinRayTransport<FieldSystem, TIntegrator> transport, int[] counts)
        where TIntegrator : unmanaged, IIntegrator<GrinState>
    {
        const int maxSegments = 256;
        using var owner = new DeviceBuffers();
        GrinFrame frame = GrinFrameBuilder.Build(accelerator, snapshot, in transport, maxSegments, owner);
        frame.Samples = frame.SamplesPerPixel;
        frame.Row0 = 0;
        int rays = frame.Width * snapshot.Camera.Height * frame.Samples;
        var policy = RefinePolicy.Of(snapshot, transport.CanRetrace);
        DeviceGeometry geometry = DeviceGeometryBuilder.Upload(accelerator, snapshot, owner);
        using MemoryBuffer1D<GrinOutcome, Stride1D.Dense> outcomeBuffer = accelerator.Allocate1D<GrinOutcome>(rays);
        using MemoryBuffer1D<DeviceHit<RayState3>, Stride1D.Dense> hitBuffer = accelerator.Allocate1D<DeviceHit<RayState3>>(rays);
        var kernel = accelerator.LoadAutoGroupedStreamKernel<Index1D, GrinFrame, DeviceGeometry, DeviceRefinePolicy, ArrayView<GrinOutcome>, ArrayView<DeviceHit<RayState3>>>(
            GrinHitKernel<TIntegrator>.Trace);
        kernel(rays, frame, geometry, DeviceRefinePolicy.Of(policy), outcomeBuffer.View, hitBuffer.View);
        accelerator.Synchronize();
        GrinOutcome[] outcomes = outcomeBuffer.GetAsArray1D();
        DeviceHit<RayState3>[] hits = hitBuffer.GetAsArray1D();

        var cpuGeometry = new BVHGeometryQueryProvider(snapshot);
        for (int ray = 0; ray < rays; ray++)
        {
            int pixel = ray / frame.Samples, sample = ray % frame.Samples;
            var sink = new RefinedFirstHitSink<GrinRayTransport<FieldSystem, TIntegrator>, RayState3, BVHGeometryQueryProvider, Cap>(
                new RayHitSearch<GrinRayTransport<FieldSystem, TIntegrator>, RayState3, BVHGeometryQueryProvider>(transport, cpuGeometry, policy, policy.SingleRay),
                new Cap(maxSegments));
            RayState3 start = CameraRays.Of(in frame.Camera, frame.Seed, frame.SamplesPerPixel, pixel % frame.Width, pixel / frame.Width, sample);
            TransportResult cpu = transport.Advance(start, ref sink, ref sink);
            ref RayHitSearch<GrinRayTransport<FieldSystem, TIntegrator>, RayState3, BVHGeometryQueryProvider> s = ref sink.Search;
            DeviceHit<RayState3> d = hits[ray];
            counts[0]++;
            bool cpuRefined = s.Tally.Refined + s.Tally.Fallbacks > 0;
            Assert.Equal(cpuRefined, d.NeedsHost == 1);
            if (cpuRefined) { counts[2]++; continue; }
            Assert.Equal(s.Hit, d.Hit == 1);
            Assert.Equal(s.Candidates, d.Candidates);
            var device = outcomes[ray].ToTransportResult();
            Assert.Equal((cpu.Steps, cpu.Segments, cpu.Termination), (device.Steps, device.Segments, device.Termination));
            Assert.Equal(cpu.Final.Position, device.Final.Position);
            if (!s.Hit) continue;
            counts[1]++;
            Assert.Equal((s.HitInfo.InstanceIndex, s.HitInfo.PrimitiveId, s.HitInfo.T, s.HitInfo.U, s.HitInfo.V), (d.HitInfo.InstanceIndex, d.HitInfo.PrimitiveId, d.HitInfo.T, d.HitInfo.U, d.HitInfo.V));
            Assert.Equal((s.HitInfo.Position, s.HitInfo.Normal), (d.HitInfo.Position, d.HitInfo.Normal));
            Assert.Equal((s.PathToHit, s.HitSegment, s.HitSteps), (d.PathToHit, d.HitSegment, d.HitSteps));
            Assert.Equal(s.HitPieceState.Position, d.HitPieceState.Position);
        }
    }

    private struct Cap(int cap) : ISegmentSink
    {
        private int _count;

        public bool Accept(in RaySeg segment) => ++_count < cap;
    }
}
