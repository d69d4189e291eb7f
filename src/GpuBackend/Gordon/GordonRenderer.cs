using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Kernels;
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
/// A Gordon-media frame (<c>transportModel GordonGeodesic</c>): Pass-1 of every camera ray on the device
/// (<see cref="GordonKernel"/>), band by band, and the chains handed to the CPU's own deferred band renderer over the same
/// transport (its SIMD-free form, whose steps are bit-identical), whose Pass-2 (first hit along the chain with curved-hit
/// retracing, surface shading, shadows, AOVs) runs on the host exactly as in a deferred CPU render.
/// </summary>
internal sealed class GordonRenderer<TIntegrator>(GpuDevice device, SceneSnapshot snapshot, GeodesicTransport<CpuGordonMetric, TIntegrator> transport,
    RenderOptions options, RenderStats stats, int batchRays, int slotsPerRay)
    where TIntegrator : struct, IIntegrator<RayState4>
{
    public FilmBuffer Render()
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        var bands = new BandRenderer<GeodesicTransport<CpuGordonMetric, GordonIntegrator>, GeodesicSegmentStart, BVHGeometryQueryProvider>(
            snapshot, GordonFrameBuilder.Scalar(in transport), new BVHGeometryQueryProvider(snapshot), film, options.MaxSegmentsPerRay, deferPass2: true);
        using var owner = new DeviceBuffers();
        GordonFrame frame = GordonFrameBuilder.Build(device.Accelerator, snapshot, in transport, options.MaxSegmentsPerRay, owner);
        int spp = frame.SamplesPerPixel, raysPerRow = film.Width * spp;
        int rowsPerBand = Math.Max(1, batchRays / raysPerRow);
        frame.Samples = spp;
        var launcher = new Launcher(device, frame);
        var chains = new DeviceChainSource<GeodesicSegmentStart, RayOutcome, Launcher>(launcher, film.Width, spp,
            Math.Min(slotsPerRay, options.MaxSegmentsPerRay), options.MaxSegmentsPerRay);
        DeviceBandLoop.Run(bands, chains, y0 => launcher.Row0 = y0, film, 0, spp, rowsPerBand, options, stats);
        return film;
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
