using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Kernels;

/// <summary>
/// The kernels' SIMD-free state against the CPU's lane-parallel <see cref="RayState4"/>, on the CPU without ILGPU: the same
/// integrator over <see cref="ScalarRayState4"/> must reproduce every result bit for bit (same IEEE products and sums, no
/// fused multiply-add), for each integrator the GPU backend offers, on rays that hit the disk, escape and fall in.
/// </summary>
public sealed class ScalarStateIntegratorTests
{
    [Fact]
    public void Dopri5IsBitIdentical() => Compare<DormandPrince5<RayState4>, ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>>();

    [Fact]
    public void Rk4IsBitIdentical() => Compare<RungeKutta4<RayState4>, ScalarStateIntegrator<RungeKutta4<ScalarRayState4>>>();

    [Fact]
    public void Rkf45IsBitIdentical() => Compare<RungeKuttaFehlberg45<RayState4>, ScalarStateIntegrator<RungeKuttaFehlberg45<ScalarRayState4>>>();

    private static void Compare<TLanes, TScalar>() where TLanes : struct, IIntegrator<RayState4> where TScalar : struct, IIntegrator<RayState4>
    {
        var metric = new KerrSchildMetric(1, 0.9);
        var settings = new GeodesicSettings(tolerance: 1e-7, initialStep: 0.5, maxStep: 1e3, escapeRadius: 200, maxSteps: 4000, projectEverySteps: 8);
        var origin = new Double3(60, 0, 12);
        var launch = new TetradLaunch(ObserverKind.Static, 0, origin, new Double3(0, 1, 0), new Double3(-0.196, 0, 0.98), new Double3(-0.98, 0, -0.196));
        var disk = new ThinDisk(6, 20);
        var lanes = new GeodesicTransport<KerrSchildMetric, TLanes>(metric, settings, launch, disk);
        var scalar = new GeodesicTransport<KerrSchildMetric, TScalar>(metric, settings, launch, disk);
        int[] ends = new int[8];
        for (int i = 0; i < 64; i++)
        {
            // A fan across the hole: through the shadow, the photon ring, the disk and out to the sky.
            var start = new RayState3(origin, launch.ToWorld(new Double3(-0.25 + i / 126.0, 0.12 * Math.Sin(i), 1)));
            var a = new NoSink();
            var b = new NoSink();
            GeodesicResult ra = lanes.AdvanceScene(start, ref a), rb = scalar.AdvanceScene(start, ref b);
            Assert.True(ra.Final.SameBits(rb.Final), $"ray {i}: final states differ");
            Assert.Equal(ra.Transport.Steps, rb.Transport.Steps);
            Assert.Equal(ra.Transport.RejectedSteps, rb.Transport.RejectedSteps);
            Assert.Equal(BitConverter.DoubleToInt64Bits(ra.Transport.Final.PathLength), BitConverter.DoubleToInt64Bits(rb.Transport.Final.PathLength));
            Assert.Equal(ra.Transport.Termination, rb.Transport.Termination);
            ends[(int)ra.Transport.Termination]++;
        }
        int kinds = 0;
        foreach (int n in ends) if (n > 0) kinds++;
        Assert.True(kinds >= 2, "the fan must end in more than one way to mean anything");
    }

    private struct NoSink : ISegmentSink
    {
        public readonly bool Accept(in RaySeg segment) => true;
    }
}
