using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// The flattening step of a GRIN scene: the snapshot's fields as <see cref="FlatFieldTable"/> records and packed floats, the
/// volumes' boxes and the curvature grid's cells, uploaded once per frame, with the transport settings and camera of the
/// CPU's own <see cref="GrinRayTransport{TField, TIntegrator}"/> (chosen by its <see cref="TransportSelector"/>).
/// </summary>
public static class GrinFrameBuilder
{
    /// <summary>The frame of <paramref name="snapshot"/>'s transport <paramref name="transport"/>; its buffers go to <paramref name="owner"/>.</summary>
    public static GrinFrame Build<TIntegrator>(Accelerator accelerator, SceneSnapshot snapshot, in GrinRayTransport<FieldSystem, TIntegrator> transport,
        int maxSegmentsPerRay, DeviceBuffers owner) where TIntegrator : struct, IIntegrator<GrinState>
    {
        var flat = FlatFieldTable.Of(snapshot.Fields, snapshot.FieldParams);
        var records = ViewValues<FieldRecord>.Upload(accelerator, flat.Records, owner);
        var parameters = ViewValues<float>.Upload(accelerator, flat.Parameters, owner);
        FieldVolumes volumes = transport.Volumes;
        CurvatureBoundGrid grid = volumes.Curvature;
        var boxes = ViewValues<Aabb3>.Upload(accelerator, volumes.Boxes, owner);
        var cells = ViewValues<double>.Upload(accelerator, grid.Cells, owner);
        TransportSettings settings = transport.Settings;
        if (default(TIntegrator).HasErrorEstimate)
            // The kernel's controller skips its argument checks (kernels cannot throw): make them once here.
            _ = new AdaptiveStepController(settings.MinStepLength, settings.MaxStepLength, settings.Tolerance, settings.Tolerance);
        return new GrinFrame
        {
            Field = new TableField<DeviceFieldTable>(new DeviceFieldTable(records.View, records.Count, parameters.View)),
            Volumes = new FlatFieldVolumes<ViewValues<Aabb3>, ViewValues<double>>(boxes, grid.Shape, cells),
            Settings = GrinSettings.Of(in settings),
            Camera = new PinholeCamera(snapshot.Camera),
            Seed = snapshot.Render.Seed,
            Width = snapshot.Camera.Width,
            SamplesPerPixel = System.Math.Max(1, snapshot.Camera.SamplesPerPixel),
            MaxSegmentsPerRay = maxSegmentsPerRay,
        };
    }
}
