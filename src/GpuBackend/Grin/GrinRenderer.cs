using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// A GRIN frame, band by band: Pass-1 and Pass-2 of every camera ray on the device (<see cref="GrinHitKernel{TIntegrator}"/>:
/// each segment tested against the device geometry as it is produced, the ray stopped at its first hit), the rays it routes
/// to the host (a segment the CPU would refine) traced again by <see cref="GrinKernel{TIntegrator}"/> recording their chains
/// for the CPU's own deferred Pass-2 (first hit with curved-hit refinement), and every ray shaded on the host by the CPU's
/// band renderer (surface shading, shadows and specular paths, AOVs) exactly as in a CPU render.
/// </summary>
internal sealed class GrinRenderer<TIntegrator>(GpuDevice device, SceneSnapshot snapshot, GrinRayTransport<FieldSystem, TIntegrator> transport,
    RenderOptions options, RenderStats stats, int batchRays, int slotsPerRay)
    where TIntegrator : unmanaged, IIntegrator<GrinState>
{
    public FilmBuffer Render()
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        var bands = new BandRenderer<GrinRayTransport<FieldSystem, TIntegrator>, RayState3, BVHGeometryQueryProvider>(
            snapshot, transport, new BVHGeometryQueryProvider(snapshot), film, options.MaxSegmentsPerRay, deferPass2: true);
        using var owner = new DeviceBuffers();
        GrinFrame frame = GrinFrameBuilder.Build(device.Accelerator, snapshot, in transport, options.MaxSegmentsPerRay, owner);
        int spp = frame.SamplesPerPixel, raysPerRow = film.Width * spp;
        int rowsPerBand = Math.Max(1, batchRays / raysPerRow);
        frame.Samples = spp;
        var launcher = new Launcher(device, frame);
        var chains = new DeviceChainSource<RayState3, GrinOutcome, Launcher>(launcher, film.Width, spp,
            Math.Min(slotsPerRay, options.MaxSegmentsPerRay), options.MaxSegmentsPerRay);
        DeviceGeometry geometry = DeviceGeometryBuilder.Upload(device.Accelerator, snapshot, owner);
        var hits = new HitLauncher(device, frame, geometry, DeviceRefinePolicy.Of(RefinePolicy.Of(snapshot, transport.CanRetrace)));
        var source = new DeviceHitSource<RayState3, GrinOutcome, HitLauncher, Launcher>(hits, chains, film.Width, spp);
        DeviceBandLoop.Run(bands, source, y0 => hits.Row0 = launcher.Row0 = y0, film, 0, spp, rowsPerBand, options, stats);
        return film;
    }

    private delegate void HitKernel(Index1D index, GrinFrame frame, DeviceGeometry geometry, DeviceRefinePolicy policy, ArrayView<GrinOutcome> outcomes,
        ArrayView<DeviceHit<RayState3>> hits);

    /// <summary>The GRIN hit kernel of one integrator (compiled once per device) over the frame's current band.</summary>
    private sealed class HitLauncher(GpuDevice device, GrinFrame frame, DeviceGeometry geometry, DeviceRefinePolicy policy) : IHitLauncher<RayState3, GrinOutcome>
    {
        public int Row0 { set => frame.Row0 = value; }

        public Accelerator Accelerator => device.Accelerator;

        public void Launch(int rays, ArrayView<GrinOutcome> outcomes, ArrayView<DeviceHit<RayState3>> hits)
        {
            var kernel = (HitKernel)device.Kernels.GetOrAdd(typeof(GrinHitKernel<TIntegrator>), _ =>
            {
                var k = device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, GrinFrame, DeviceGeometry, DeviceRefinePolicy, ArrayView<GrinOutcome>,
                    ArrayView<DeviceHit<RayState3>>>(GrinHitKernel<TIntegrator>.Trace);
                return new HitKernel((i, f, g, p, o, h) => k(i, f, g, p, o, h));
            });
            kernel(rays, frame, geometry, policy, outcomes, hits);
            device.Accelerator.Synchronize();
        }
    }

    private delegate void TraceKernel(Index1D index, GrinFrame frame, ArrayView<int> rays, DeviceChains<RayState3> chains, int slots, ArrayView<GrinOutcome> results);

    /// <summary>The GRIN kernel of one integrator (compiled once per device) over the frame's current band.</summary>
    private sealed class Launcher(GpuDevice device, GrinFrame frame) : IChainLauncher<RayState3, GrinOutcome>
    {
        public int Row0 { set => frame.Row0 = value; }

        public Accelerator Accelerator => device.Accelerator;

        public void Launch(ArrayView<int> rays, int slots, DeviceChains<RayState3> chains, ArrayView<GrinOutcome> outcomes)
        {
            var kernel = (TraceKernel)device.Kernels.GetOrAdd(typeof(GrinKernel<TIntegrator>), _ =>
            {
                var k = device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, GrinFrame, ArrayView<int>, DeviceChains<RayState3>, int, ArrayView<GrinOutcome>>(
                    GrinKernel<TIntegrator>.Trace);
                return new TraceKernel((i, f, r, c, s, o) => k(i, f, r, c, s, o));
            });
            kernel((int)rays.Length, frame, rays, chains, slots, outcomes);
            device.Accelerator.Synchronize();
        }
    }
}
