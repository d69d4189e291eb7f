using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using CpuGordonMetric = XPrimeRay.RendererCore.Relativity.Gordon.GordonMetric<XPrimeRay.RendererCore.Fields.FieldSystem,
    XPrimeRay.RendererCore.Relativity.Gordon.MediumVelocityField, XPrimeRay.RendererCore.Transport.FieldVolumes>;
using GordonIntegrator = XPrimeRay.RendererCore.Relativity.Geodesics.ScalarStateIntegrator<
    XPrimeRay.RendererCore.Integrators.DormandPrince5<XPrimeRay.RendererCore.Relativity.Geodesics.ScalarRayState4>>;

namespace XPrimeRay.GpuBackend.Gordon;

/// <summary>
/// A Gordon-media frame (<c>transportModel GordonGeodesic</c>), band by band: Pass-1 and Pass-2 of every camera ray on the
/// device (<see cref="GordonKernel.TraceHits"/>: each segment tested against the device geometry as it is produced), the rays
/// it routes to the host (a segment the CPU would refine) traced again by <see cref="GordonKernel.Trace"/> recording their
/// chains for the CPU's own deferred Pass-2 over the same transport (its SIMD-free form, whose steps are bit-identical;
/// first hit with curved-hit retracing), and every ray shaded on the host by the CPU's band renderer (surfaces, shadows, AOVs).
/// </summary>
internal sealed class GordonRenderer<TIntegrator>(GpuDevice device, SceneSnapshot snapshot, GeodesicTransport<CpuGordonMetric, TIntegrator> transport,
    RenderOptions options, RenderStats stats, int batchRays, int slotsPerRay)
    where TIntegrator : struct, IIntegrator<RayState4>
{
    public FilmBuffer Render()
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        GeodesicTransport<CpuGordonMetric, GordonIntegrator> scalar = GordonFrameBuilder.Scalar(in transport);
        var bands = new BandRenderer<GeodesicTransport<CpuGordonMetric, GordonIntegrator>, GeodesicSegmentStart, BVHGeometryQueryProvider>(
            snapshot, scalar, new BVHGeometryQueryProvider(snapshot), film, options.MaxSegmentsPerRay, deferPass2: true);
        using var owner = new DeviceBuffers();
        GordonFrame frame = GordonFrameBuilder.Build(device.Accelerator, snapshot, in transport, options.MaxSegmentsPerRay, owner);
        int spp = frame.SamplesPerPixel, raysPerRow = film.Width * spp;
        int rowsPerBand = Math.Max(1, batchRays / raysPerRow);
        frame.Samples = spp;
        var launcher = new Launcher(device, frame);
        var chains = new DeviceChainSource<GeodesicSegmentStart, RayOutcome, Launcher>(launcher, film.Width, spp,
            Math.Min(slotsPerRay, options.MaxSegmentsPerRay), options.MaxSegmentsPerRay);
        DeviceGeometry geometry = DeviceGeometryBuilder.Upload(device.Accelerator, snapshot, owner);
        var policy = DeviceRefinePolicy.Of(RefinePolicy.Of(snapshot, scalar.CanRetrace));
        var hits = new HitLauncher(device, frame, geometry, policy);
        var source = new DeviceHitSource<GeodesicSegmentStart, RayOutcome, HitLauncher, Launcher>(hits, chains, film.Width, spp);
        DeviceBandLoop.Run(bands, source, y0 => hits.Row0 = launcher.Row0 = y0, film, 0, spp, rowsPerBand, options, stats);
        return film;
    }

    /// <summary>The Gordon hit kernel (compiled once per device) over the frame's current band.</summary>
    private sealed class HitLauncher(GpuDevice device, GordonFrame frame, DeviceGeometry geometry, DeviceRefinePolicy policy)
        : IHitLauncher<GeodesicSegmentStart, RayOutcome>
    {
        public int Row0 { set => frame.Row0 = value; }

        public Accelerator Accelerator => device.Accelerator;

        public void Launch(int rays, ArrayView<RayOutcome> outcomes, ArrayView<DeviceHit<GeodesicSegmentStart>> hits)
        {
            GordonKernel.HitsOn(device)(rays, frame, geometry, policy, outcomes, hits);
            device.Accelerator.Synchronize();
        }
    }

    /// <summary>The Gordon kernel (compiled once per device) over the frame's current band.</summary>
    private sealed class Launcher(GpuDevice device, GordonFrame frame) : IChainLauncher<GeodesicSegmentStart, RayOutcome>
    {
        public int Row0 { set => frame.Row0 = value; }

        public Accelerator Accelerator => device.Accelerator;

        public void Launch(ArrayView<int> rays, int slots, DeviceChains<GeodesicSegmentStart> chains, ArrayView<RayOutcome> outcomes)
        {
            GordonKernel.On(device)((int)rays.Length, frame, rays, chains, slots, outcomes);
            device.Accelerator.Synchronize();
        }
    }
}
