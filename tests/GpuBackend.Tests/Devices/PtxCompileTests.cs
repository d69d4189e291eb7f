using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Gordon;
using XPrimeRay.GpuBackend.Grin;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Devices;

/// <summary>
/// Every kernel the GPU backend launches for the bundled scenes it accepts, compiled to PTX by ILGPU's PTX backend without a
/// CUDA driver or device (<see cref="PtxCompiler"/>): the check that the CUDA path accepts the shared physics (no libdevice,
/// no AVX, no managed objects). It cannot fail silently: ILGPU throws, naming the construct, where one has no PTX form.
/// </summary>
public sealed class PtxCompileTests
{
    private static readonly string[] MetricScenes = ["kerr-disk", "kerr-orbit-shot", "kerr-spiral-shot", "gargantua-disk", "gargantua-orbit", "gargantua-zamo", "wormhole"];
    private static readonly string[] GrinScenes = ["box-linear", "default", "eaton", "luneburg", "mesh-lens", "optics",
        "sphere-exponential", "sphere-linear", "sphere-polynomial", "sphere-power"];

    [Fact]
    public void EveryKernelOfTheBundledScenesCompilesToPtxWithoutADevice()
    {
        var kernels = new SortedDictionary<string, MethodInfo>(StringComparer.Ordinal);
        foreach (string name in MetricScenes)
        {
            SceneSnapshot snapshot = SnapshotBuilder.Build(Scenes.Load(name, 8, 6));
            GeodesicFrameBuilder.Build(snapshot, 0, 1, 64, new GeodesicKernels(kernels));
        }
        foreach (string name in GrinScenes)
            TransportSelector.Run(SnapshotBuilder.Build(Scenes.Load(name, 8, 6)), new GrinKernels(kernels));
        Assert.True(kernels.Count >= 4, $"expected the geodesic and GRIN kernels, found {kernels.Count}");
        MethodInfo blas = typeof(BlasHitKernel).GetMethod(nameof(BlasHitKernel.ClosestHits))!;
        kernels[Key(blas)] = blas;
        MethodInfo geometry = typeof(GeometryHitKernel).GetMethod(nameof(GeometryHitKernel.ClosestHits))!;
        kernels[Key(geometry)] = geometry;
        // gordon-flow's Pass-1 and hit kernels (flat Gordon media): one of each whatever the scene's velocity law.
        MethodInfo gordon = typeof(XPrimeRay.GpuBackend.Gordon.GordonKernel).GetMethod(nameof(XPrimeRay.GpuBackend.Gordon.GordonKernel.Trace))!;
        kernels[Key(gordon)] = gordon;
        MethodInfo gordonHits = typeof(XPrimeRay.GpuBackend.Gordon.GordonKernel).GetMethod(nameof(XPrimeRay.GpuBackend.Gordon.GordonKernel.TraceHits))!;
        kernels[Key(gordonHits)] = gordonHits;
        // kerr-lens's chain and hit kernels (a curved Gordon medium): the background the CPU's selector picks for the scene's metric.
        SceneSnapshot lens = SnapshotBuilder.Build(Scenes.Load("kerr-lens", 8, 6));
        TransportSelector.RunGeodesic(lens.Metric!, TetradLaunch.ForCamera(lens.Camera, lens.Metric!.Observer, lens.Metric.OrbitRadius),
            new CurvedGordonKernels(kernels), lens);

        using var ptx = new PtxCompiler();
        var failures = new List<string>();
        foreach ((string key, MethodInfo kernel) in kernels)
        {
            try
            {
                string text = ptx.Compile(kernel);
                Assert.Contains(".entry", text, StringComparison.Ordinal);
                Assert.DoesNotContain("__nv_", text, StringComparison.Ordinal); // no libdevice call left
            }
            catch (Exception e) when (e is not Xunit.Sdk.XunitException)
            {
                failures.Add($"{key}: {e}");
            }
        }
        Assert.True(failures.Count == 0, string.Join("\n", failures));
    }

    private static string Key(MethodInfo m) => $"{m.DeclaringType!.Name}[{string.Join(",", m.DeclaringType.GetGenericArguments().Select(t => t.Name + "<" + string.Join(",", t.GetGenericArguments().Select(a => a.Name)) + ">"))}].{m.Name}";

    private readonly struct GeodesicKernels(SortedDictionary<string, MethodInfo> found) : IGeodesicFrameConsumer
    {
        public void Run<TMetric, TIntegrator>(GeodesicFrame<TMetric, TIntegrator> frame)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            Type kernel = typeof(GeodesicKernel<,>).MakeGenericType(typeof(TMetric), typeof(TIntegrator));
            foreach (string name in new[] { nameof(GeodesicKernel<KerrSchildMetric, RungeKutta4<RayState4>>.Trace), nameof(GeodesicKernel<KerrSchildMetric, RungeKutta4<RayState4>>.TraceChains) })
            {
                MethodInfo m = kernel.GetMethod(name)!;
                found[Key(m)] = m;
            }
            MethodInfo hits = typeof(GeodesicHitKernel<,>).MakeGenericType(typeof(TMetric), typeof(TIntegrator)).GetMethod(nameof(GeodesicHitKernel<KerrSchildMetric, RungeKutta4<RayState4>>.Trace))!;
            found[Key(hits)] = hits;
        }
    }

    private readonly struct CurvedGordonKernels(SortedDictionary<string, MethodInfo> found) : IGeodesicTransportConsumer
    {
        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            Type m = typeof(TMetric);
            Assert.True(m.IsGenericType && m.GetGenericTypeDefinition() == typeof(CurvedGordonMetric<,,>), m.Name);
            Assert.Equal(IntegratorKind.DOPRI5, default(TIntegrator).Kind);
            Type kernel = typeof(CurvedGordonKernel<,>).MakeGenericType(m.GetGenericArguments()[0], typeof(ScalarStateIntegrator<DormandPrince5<ScalarRayState4>>));
            foreach (string name in new[] { "Trace", "TraceHits" })
            {
                MethodInfo k = kernel.GetMethod(name)!;
                found[Key(k)] = k;
            }
        }
    }

    private readonly struct GrinKernels(SortedDictionary<string, MethodInfo> found) : ITransportConsumer
    {
        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            Type t = typeof(TTransport);
            Assert.True(t.IsGenericType && t.GetGenericTypeDefinition() == typeof(GrinRayTransport<,>) && t.GetGenericArguments()[0] == typeof(FieldSystem), t.Name);
            MethodInfo m = typeof(GrinKernel<>).MakeGenericType(t.GetGenericArguments()[1]).GetMethod(nameof(GrinKernel<RungeKutta4<GrinState>>.Trace))!;
            found[Key(m)] = m;
            MethodInfo hits = typeof(GrinHitKernel<>).MakeGenericType(t.GetGenericArguments()[1]).GetMethod(nameof(GrinHitKernel<RungeKutta4<GrinState>>.Trace))!;
            found[Key(hits)] = hits;
        }
    }
}
