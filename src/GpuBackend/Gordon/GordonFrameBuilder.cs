using System;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Grin;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using CpuGordonMetric = XPrimeRay.RendererCore.Relativity.Gordon.GordonMetric<XPrimeRay.RendererCore.Fields.FieldSystem,
    XPrimeRay.RendererCore.Relativity.Gordon.MediumVelocityField, XPrimeRay.RendererCore.Transport.FieldVolumes>;
using DeviceGordonMetric = XPrimeRay.RendererCore.Relativity.Gordon.GordonMetric<
    XPrimeRay.RendererCore.Fields.TableField<XPrimeRay.GpuBackend.Grin.DeviceFieldTable>,
    XPrimeRay.RendererCore.Relativity.Gordon.FlatVelocityField<XPrimeRay.GpuBackend.Kernels.ViewValues<XPrimeRay.RendererCore.Relativity.Gordon.FlatVelocityRegion>>,
    XPrimeRay.RendererCore.Transport.FlatFieldVolumes<XPrimeRay.GpuBackend.Kernels.ViewValues<XPrimeRay.RendererCore.Common.Aabb3>, XPrimeRay.GpuBackend.Kernels.ViewValues<double>>>;
using GordonIntegrator = XPrimeRay.RendererCore.Relativity.Geodesics.ScalarStateIntegrator<
    XPrimeRay.RendererCore.Integrators.DormandPrince5<XPrimeRay.RendererCore.Relativity.Geodesics.ScalarRayState4>>;

namespace XPrimeRay.GpuBackend.Gordon;

/// <summary>
/// The flattening step of a Gordon-media scene: the CPU's own Gordon transport (chosen and validated by its
/// <see cref="RendererCore.Tiers.TransportSelector"/>) with its metric's three tables uploaded (the fields as
/// <see cref="FlatFieldTable"/> records and packed floats, the velocity regions as <see cref="FlatVelocityRegion"/>s, the media
/// boxes and curvature cells), re-instantiated over those device buffers and the SIMD-free DOPRI5.
/// </summary>
public static class GordonFrameBuilder
{
    /// <summary>The frame of <paramref name="snapshot"/>'s Gordon transport <paramref name="transport"/>; its buffers go to <paramref name="owner"/>.</summary>
    /// <exception cref="ArgumentException">The transport launches through a tetrad or its chart is not Cartesian (the CPU's Gordon selector makes neither).</exception>
    public static GordonFrame Build<TIntegrator>(Accelerator accelerator, SceneSnapshot snapshot, in GeodesicTransport<CpuGordonMetric, TIntegrator> transport,
        int maxSegmentsPerRay, DeviceBuffers owner) where TIntegrator : struct, IIntegrator<RayState4>
    {
        CpuGordonMetric cpu = transport.Metric;
        if (transport.Launch.Enabled || cpu.Chart != MetricChart.Cartesian)
            throw new ArgumentException("the Gordon kernel launches scene rays in a Cartesian chart without an observer tetrad", nameof(transport));
        var flat = FlatFieldTable.Of(snapshot.Fields, snapshot.FieldParams);
        var records = ViewValues<FieldRecord>.Upload(accelerator, flat.Records, owner);
        var parameters = ViewValues<float>.Upload(accelerator, flat.Parameters, owner);
        var index = new TableField<DeviceFieldTable>(new DeviceFieldTable(records.View, records.Count, parameters.View));
        var velocity = new FlatVelocityField<ViewValues<FlatVelocityRegion>>(
            ViewValues<FlatVelocityRegion>.Upload(accelerator, FlatVelocityRegion.Of(cpu.Velocity), owner));
        DeviceGordonMetric metric = cpu.HasMedia ? new(index, velocity, Volumes(accelerator, cpu.Media, owner)) : new(index, velocity);
        GeodesicSettings settings = transport.Settings;
        return new GordonFrame
        {
            Transport = new GeodesicTransport<DeviceGordonMetric, GordonIntegrator>(metric, settings, transport.Launch, transport.Disk, transport.Placement),
            Camera = new PinholeCamera(snapshot.Camera),
            Seed = snapshot.Render.Seed,
            Width = snapshot.Camera.Width,
            SamplesPerPixel = Math.Max(1, snapshot.Camera.SamplesPerPixel),
            MaxSegmentsPerRay = maxSegmentsPerRay,
        };
    }

    /// <summary>The same CPU transport stepped by the SIMD-free DOPRI5 the kernel runs (for the host's Pass-2 retraces).</summary>
    public static GeodesicTransport<CpuGordonMetric, GordonIntegrator> Scalar<TIntegrator>(in GeodesicTransport<CpuGordonMetric, TIntegrator> transport)
        where TIntegrator : struct, IIntegrator<RayState4> =>
        new(transport.Metric, transport.Settings, transport.Launch, transport.Disk, transport.Placement);

    private static FlatFieldVolumes<ViewValues<Aabb3>, ViewValues<double>> Volumes(Accelerator accelerator, FieldVolumes volumes, DeviceBuffers owner)
    {
        CurvatureBoundGrid grid = volumes.Curvature;
        return new(ViewValues<Aabb3>.Upload(accelerator, volumes.Boxes, owner), grid.Shape, ViewValues<double>.Upload(accelerator, grid.Cells, owner));
    }
}
