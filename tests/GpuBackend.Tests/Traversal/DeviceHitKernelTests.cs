using System;
using System.Reflection;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Traversal;

/// <summary>
/// Pass-1 and Pass-2 in one kernel (<see cref="GeodesicHitKernel{TMetric, TIntegrator}"/>: each geodesic segment tested on the
/// device as it is produced) against the CPU's own streaming Pass-2 (<see cref="RefinedFirstHitSink{TTransport, TStart, TGeometry, TInner}"/>
/// over <see cref="BVHGeometryQueryProvider"/>, the same frame's transport, single-ray budgets), every camera ray of a small
/// Kerr and an Ellis-wormhole scene given spheres and a box. A ray the device hands to the host must be exactly a ray the CPU
/// refined (or fell back on) at some segment; every other ray must agree bit for bit: hit, instance, primitive, T, position,
/// normal, path to hit, hit segment and steps, broadphase candidates and the transport's end. Tolerance: none, as for the
/// chord test (same code, same IEEE operations on ILGPU's CPU accelerator).
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class DeviceHitKernelTests(SharedDevice shared)
{
    private static readonly MethodInfo CompareMethod = typeof(DeviceHitKernelTests).GetMethod(nameof(Compare), BindingFlags.NonPublic | BindingFlags.Static)!;

    /// <summary>With refinement (the default) the rays near the primitives bend more than τ and go to the host; without it every ray stays on the device.</summary>
    [Theory]
    [InlineData("kerr-disk", true)]
    [InlineData("kerr-disk", false)]
    [InlineData("wormhole", true)]
    [InlineData("wormhole", false)]
    public void DeviceHitsOfEveryCameraRayAreTheCpuStreamingPass2s(string name, bool refine)
    {
        SceneDescription scene = Scenes.Load(name, 20, 14);
        scene = scene with
        {
            Primitives =
            [
                new PrimitiveDesc { Path = "beside", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0, 12, 8), default, new Double3(3, 3, 3)) },
                new PrimitiveDesc { Path = "behind", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(-30, -6, 0), default, new Double3(6, 6, 6)) },
                new PrimitiveDesc { Path = "front", Kind = PrimitiveKind.Box, WorldFromLocal = Affine3.FromTrs(new Double3(40, -9, -4), new Double3(20, 30, 0), new Double3(4, 4, 4)) },
            ],
            Render = scene.Render with { RefineRelativeTolerance = refine ? scene.Render.RefineRelativeTolerance : 0 },
        };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);
        var run = new FrameRun(shared.Device.Accelerator, snapshot);
        GeodesicFrameBuilder.Build(snapshot, 0, 1, 256, run);
        if (refine) Assert.True(run.Routed > 0, $"{name}: no ray needed refinement ({run.Rays} rays, {run.Hits} device hits)");
        else Assert.True(run.Hits > 0 && run.Routed == 0, $"{name}: {run.Hits} device hits, {run.Routed} routed of {run.Rays} rays");
        Assert.True(run.Hits + run.Routed < run.Rays, $"{name}: every ray hit or was routed");
    }

    private sealed class FrameRun(Accelerator accelerator, SceneSnapshot snapshot) : IGeodesicFrameConsumer
    {
        public int Rays, Hits, Routed;

        public void Run<TMetric, TIntegrator>(GeodesicFrame<TMetric, TIntegrator> frame)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            try { CompareMethod.MakeGenericMethod(typeof(TMetric), typeof(TIntegrator)).Invoke(null, [this, accelerator, snapshot, frame]); }
            catch (TargetInvocationException e) when (e.InnerException is { } inner) { System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(inner).Throw(); }
        }
    }

    private static void Compare<TMetric, TIntegrator>(FrameRun run, Accelerator accelerator, SceneSnapshot snapshot, GeodesicFrame<TMetric, TIntegrator> frame)
        where TMetric : unmanaged, IMetricField where TIntegrator : unmanaged, IIntegrator<RayState4>
    {
        int rays = frame.Width * snapshot.Camera.Height * frame.Samples;
        var policy = RefinePolicy.Of(snapshot, frame.Transport.CanRetrace);
        using var owner = new DeviceBuffers();
        DeviceGeometry geometry = DeviceGeometryBuilder.Upload(accelerator, snapshot, owner);
        using MemoryBuffer1D<GeodesicFrame<TMetric, TIntegrator>, Stride1D.Dense> frames = accelerator.Allocate1D(new[] { frame });
        using MemoryBuffer1D<RayOutcome, Stride1D.Dense> outcomeBuffer = accelerator.Allocate1D<RayOutcome>(rays);
        using MemoryBuffer1D<DeviceHit<GeodesicSegmentStart>, Stride1D.Dense> hitBuffer = accelerator.Allocate1D<DeviceHit<GeodesicSegmentStart>>(rays);
        var kernel = accelerator.LoadAutoGroupedStreamKernel<Index1D, ArrayView<GeodesicFrame<TMetric, TIntegrator>>, DeviceGeometry, DeviceRefinePolicy,
            ArrayView<RayOutcome>, ArrayView<DeviceHit<GeodesicSegmentStart>>, long>(GeodesicHitKernel<TMetric, TIntegrator>.Trace);
        kernel(rays, frames.View, geometry, DeviceRefinePolicy.Of(policy), outcomeBuffer.View, hitBuffer.View, 0L);
        accelerator.Synchronize();
        RayOutcome[] outcomes = outcomeBuffer.GetAsArray1D();
        DeviceHit<GeodesicSegmentStart>[] hits = hitBuffer.GetAsArray1D();

        var cpuGeometry = new BVHGeometryQueryProvider(snapshot);
        for (int ray = 0; ray < rays; ray++)
        {
            int pixel = ray / frame.Samples, sample = frame.Sample0 + ray % frame.Samples;
            var sink = new RefinedFirstHitSink<GeodesicTransport<TMetric, TIntegrator>, GeodesicSegmentStart, BVHGeometryQueryProvider, Cap>(
                new RayHitSearch<GeodesicTransport<TMetric, TIntegrator>, GeodesicSegmentStart, BVHGeometryQueryProvider>(frame.Transport, cpuGeometry, policy, policy.SingleRay),
                new Cap(frame.MaxSegmentsPerRay));
            GeodesicResult cpu = GeodesicKernel<TMetric, TIntegrator>.TraceRay(in frame, pixel % frame.Width, pixel / frame.Width, sample, ref sink);
            ref RayHitSearch<GeodesicTransport<TMetric, TIntegrator>, GeodesicSegmentStart, BVHGeometryQueryProvider> s = ref sink.Search;
            DeviceHit<GeodesicSegmentStart> d = hits[ray];
            run.Rays++;
            bool cpuRefined = s.Tally.Refined + s.Tally.Fallbacks > 0;
            Assert.Equal(cpuRefined, d.NeedsHost == 1);
            if (cpuRefined) { run.Routed++; continue; }
            Assert.Equal(s.Hit, d.Hit == 1);
            Assert.Equal(s.Candidates, d.Candidates);
            Assert.Equal(cpu.Transport.Steps, outcomes[ray].Steps);
            Assert.Equal(cpu.Transport.Segments, outcomes[ray].Segments);
            Assert.Equal((byte)cpu.Transport.Termination, outcomes[ray].Termination);
            Assert.Equal(cpu.Transport.Final.Position, outcomes[ray].FinalPosition);
            if (!s.Hit) continue;
            run.Hits++;
            Assert.Equal((s.HitInfo.InstanceIndex, s.HitInfo.PrimitiveId, s.HitInfo.T, s.HitInfo.U, s.HitInfo.V), (d.HitInfo.InstanceIndex, d.HitInfo.PrimitiveId, d.HitInfo.T, d.HitInfo.U, d.HitInfo.V));
            Assert.Equal(s.HitInfo.Position, d.HitInfo.Position);
            Assert.Equal(s.HitInfo.Normal, d.HitInfo.Normal);
            Assert.Equal((s.PathToHit, s.HitSegment, s.HitSteps), (d.PathToHit, d.HitSegment, d.HitSteps));
            Assert.Equal((s.HitDirection, s.HitPieceStart), (d.HitDirection, d.HitPieceStart));
        }
    }

    /// <summary>The per-ray segment cap of the CPU's recorder: the segment that reaches it is the last.</summary>
    private struct Cap(int cap) : ISegmentSink
    {
        private int _count;

        public bool Accept(in RaySeg segment) => ++_count < cap;
    }
}
