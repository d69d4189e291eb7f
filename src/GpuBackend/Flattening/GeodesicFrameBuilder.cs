using System;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Flattening;

/// <summary>Receives a flattened frame with its concrete metric and (SIMD-free) integrator types.</summary>
public interface IGeodesicFrameConsumer
{
    void Run<TMetric, TIntegrator>(GeodesicFrame<TMetric, TIntegrator> frame)
        where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>;
}

/// <summary>
/// The flattening step of a metric scene: the snapshot's transport, chosen by the CPU's own <see cref="TransportSelector"/>
/// (so every setting means what it means on the CPU), re-instantiated with <see cref="ScalarStateIntegrator{TInner}"/>
/// around the same integrator (no SIMD lanes in kernels; bit-identical steps), plus the camera and the frame's samples, as one
/// blittable <see cref="GeodesicFrame{TMetric, TIntegrator}"/>. The CPU can trace the same frame through
/// <see cref="GeodesicKernel{TMetric, TIntegrator}.TraceRay"/>.
/// </summary>
public static class GeodesicFrameBuilder
{
    /// <summary>Builds the frame of <paramref name="snapshot"/> (checked by <see cref="GpuSceneSupport"/> first) and hands it on.</summary>
    public static void Build<TConsumer>(SceneSnapshot snapshot, int sample0, int samples, int maxSegmentsPerRay, TConsumer consumer)
        where TConsumer : IGeodesicFrameConsumer
    {
        var metric = snapshot.Metric ?? throw new ArgumentException("the GPU geodesic frame needs a metric scene", nameof(snapshot));
        var shape = new FrameShape(new PinholeCamera(snapshot.Camera), snapshot.Render.Seed, snapshot.Camera.Width,
            Math.Max(1, snapshot.Camera.SamplesPerPixel), sample0, samples, maxSegmentsPerRay);
        TransportSelector.RunGeodesic(metric, snapshot.Camera, new Scalarize<TConsumer>(shape, consumer));
    }

    private readonly record struct FrameShape(PinholeCamera Camera, ulong Seed, int Width, int SamplesPerPixel, int Sample0, int Samples, int MaxSegments);

    /// <summary>Swaps the CPU integrator for the same method on <see cref="ScalarRayState4"/>.</summary>
    private readonly struct Scalarize<TConsumer>(FrameShape shape, TConsumer consumer) : IGeodesicTransportConsumer where TConsumer : IGeodesicFrameConsumer
    {
        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> t)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            switch (default(TIntegrator).Kind)
            {
                case IntegratorKind.DOPRI5: Hand<TMetric, ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>>(t.Metric, t.Settings, t.Launch, t.Disk, t.Placement); break;
                case IntegratorKind.RK4: Hand<TMetric, ScalarStateIntegrator<RungeKutta4<ScalarRayState4>>>(t.Metric, t.Settings, t.Launch, t.Disk, t.Placement); break;
                case IntegratorKind.RKF45: Hand<TMetric, ScalarStateIntegrator<RungeKuttaFehlberg45<ScalarRayState4>>>(t.Metric, t.Settings, t.Launch, t.Disk, t.Placement); break;
                default: throw new NotSupportedException($"no SIMD-free form of {default(TIntegrator).Kind} for GPU kernels");
            }
        }

        private void Hand<TMetric, TScalar>(TMetric metric, GeodesicSettings settings, TetradLaunch launch, ThinDisk disk, MetricPlacement placement)
            where TMetric : struct, IMetricField where TScalar : struct, IIntegrator<RayState4> =>
            consumer.Run(new GeodesicFrame<TMetric, TScalar>
            {
                Transport = new GeodesicTransport<TMetric, TScalar>(metric, settings, launch, disk, placement),
                Camera = shape.Camera, Seed = shape.Seed, Width = shape.Width, SamplesPerPixel = shape.SamplesPerPixel,
                Sample0 = shape.Sample0, Samples = shape.Samples, MaxSegmentsPerRay = shape.MaxSegments,
            });
    }
}
