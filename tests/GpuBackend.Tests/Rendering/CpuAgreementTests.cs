using System;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Rendering;

/// <summary>
/// Every bundled scene at a small size through the GPU backend against the CPU (Core) backend, the reference.
/// Tolerances: on ILGPU's CPU accelerator the kernel's IL, once ILGPU's compiler has accepted it, runs through the .NET JIT
/// (no fused multiply-add contraction, the same libm), and the kernel integrates <c>ScalarRayState4</c>, whose sums are the
/// same IEEE operations as the CPU's 256-bit lanes: the films must be equal bit for bit (measured: max |Δ| = 0, 0 mask
/// mismatches on all six supported bundled scenes and every variant). On a CUDA device, PTX contracts a·b + c into FMA and runs
/// RendererCore's DeviceMath for exp/pow/sin (within 1–3 ulp of Math, DeviceMathTests), which perturbs step sizes by ~1e-16 relative; chaotic rays near the
/// photon ring can then end differently, so there the bound is the issue's: ≥ 99.9 % of termination masks agree and a
/// per-pixel radiance difference ≤ 1e-3 (absolute, linear radiance of order 1) outside the disagreeing pixels — a bound
/// that could only be checked on a CUDA card, which these tests then use.
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class CpuAgreementTests(SharedDevice shared)
{
    private static readonly string[] MetricNames = ["kerr-disk", "kerr-orbit-shot", "kerr-spiral-shot", "gargantua-disk", "gargantua-orbit", "gargantua-zamo", "wormhole"];

    /// <summary>GRIN (Tier-0) scenes with analytic fields: Pass-1 and Pass-2 on the device, the routed rays' Pass-2 and all shading on the host.</summary>
    private static readonly string[] GrinNames = ["box-linear", "box-slab", "default", "eaton", "equirect", "fisheye", "gordon", "luneburg", "luneburg-flythrough", "mesh-lens",
        "optics", "sphere-exponential", "sphere-linear", "sphere-polynomial", "sphere-power"];

    /// <summary>
    /// Gordon media, flat (transportModel GordonGeodesic) and curved (a Luneburg lens on the Kerr metric): Pass-1 and Pass-2 on
    /// the device, the routed rays' Pass-2 and all shading on the host.
    /// </summary>
    private static readonly string[] GordonNames = ["gordon-flow", "kerr-lens"];

    private static readonly string[] SupportedNames = [.. MetricNames, .. GrinNames, .. GordonNames];

    public static TheoryData<string> Supported => new(MetricNames);

    public static TheoryData<string> Grin => new(GrinNames);

    public static TheoryData<string> Gordon => new(GordonNames);

    [Theory]
    [MemberData(nameof(Supported))]
    public void BundledMetricSceneMatchesTheCpuBackend(string name)
    {
        SceneDescription scene = Scenes.Load(name, 32, 24);
        (FilmBuffer cpu, FilmBuffer gpu) = RenderBoth(scene);
        AssertAgree(cpu, gpu, name);
    }

    [Theory]
    [MemberData(nameof(Grin))]
    public void BundledGrinSceneMatchesTheCpuBackend(string name)
    {
        SceneDescription scene = Scenes.Load(name, 32, 24);
        (FilmBuffer cpu, FilmBuffer gpu) = RenderBoth(scene);
        AssertAgree(cpu, gpu, name);
    }

    [Theory]
    [MemberData(nameof(Gordon))]
    public void BundledGordonSceneMatchesTheCpuBackend(string name)
    {
        SceneDescription scene = Scenes.Load(name, 32, 24);
        (FilmBuffer cpu, FilmBuffer gpu) = RenderBoth(scene);
        AssertAgree(cpu, gpu, name);
    }

    /// <summary>
    /// The other analytic velocity laws through the same kernel (uniform flow, a line vortex along the lens's axis), and the
    /// lens at rest: each region's law and support are read from the device's flat velocity table.
    /// </summary>
    [Theory]
    [InlineData(MediumVelocityKind.Uniform)]
    [InlineData(MediumVelocityKind.Vortex)]
    [InlineData(null)]
    public void GordonVelocityLawsMatchTheCpuBackend(MediumVelocityKind? kind)
    {
        SceneDescription scene = Scenes.Load("gordon-flow", 12, 9);
        MediumVelocityDesc? velocity = kind switch
        {
            MediumVelocityKind.Uniform => new MediumVelocityDesc { Kind = MediumVelocityKind.Uniform, Velocity = new Double3(0.3, 0, -0.2) },
            MediumVelocityKind.Vortex => new MediumVelocityDesc { Kind = MediumVelocityKind.Vortex, Circulation = 1.5, CoreRadius = 0.4, Axis = Double3.UnitY },
            _ => null,
        };
        scene = scene with { Fields = [scene.Fields[0] with { Velocity = velocity }] };
        (FilmBuffer cpu, FilmBuffer gpu) = RenderBoth(scene);
        AssertAgree(cpu, gpu, $"gordon-flow with velocity {kind?.ToString() ?? "at rest"}");
    }

    /// <summary>The curved medium moving (uniform drift, rigid rotation about its centre) and on Schwarzschild with RK4.</summary>
    [Theory]
    [InlineData(MediumVelocityKind.Uniform, MetricKind.Kerr, IntegratorKind.DOPRI5)]
    [InlineData(MediumVelocityKind.RigidRotation, MetricKind.Kerr, IntegratorKind.DOPRI5)]
    [InlineData(null, MetricKind.Schwarzschild, IntegratorKind.RK4)]
    public void CurvedGordonVariantsMatchTheCpuBackend(MediumVelocityKind? kind, MetricKind metric, IntegratorKind integrator)
    {
        SceneDescription scene = Scenes.Load("kerr-lens", 16, 16);
        MediumVelocityDesc? velocity = kind switch
        {
            MediumVelocityKind.Uniform => new MediumVelocityDesc { Kind = MediumVelocityKind.Uniform, Velocity = new Double3(0, 0.2, -0.1) },
            MediumVelocityKind.RigidRotation => new MediumVelocityDesc { Kind = MediumVelocityKind.RigidRotation, AngularVelocity = new Double3(0, 0, 0.05) },
            _ => null,
        };
        scene = scene with
        {
            Fields = [scene.Fields[0] with { Velocity = velocity }],
            Metric = scene.Metric! with { Kind = metric, Integrator = integrator },
        };
        (FilmBuffer cpu, FilmBuffer gpu) = RenderBoth(scene);
        AssertAgree(cpu, gpu, $"kerr-lens as {metric} with {integrator}, velocity {kind?.ToString() ?? "at rest"}");
    }

    /// <summary>
    /// A metric scene with geometry (spheres beside and behind the Kerr hole, a box in front, seen through its lensing):
    /// Pass-1 and Pass-2 on the device, the CPU's deferred Pass-2 over the chains of the rays it routes to the host, shading on the host.
    /// </summary>
    [Theory]
    [InlineData(MetricKind.Kerr)]
    [InlineData(MetricKind.Ellis)]
    public void MetricSceneWithGeometryMatchesTheCpuBackend(MetricKind kind)
    {
        SceneDescription scene = Scenes.Load(kind == MetricKind.Ellis ? "wormhole" : "kerr-disk", 32, 24);
        scene = scene with
        {
            Primitives =
            [
                new PrimitiveDesc { Path = "beside", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0, 12, 8), default, new Double3(3, 3, 3)) },
                new PrimitiveDesc { Path = "behind", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(-30, -6, 0), default, new Double3(6, 6, 6)) },
                new PrimitiveDesc { Path = "front", Kind = PrimitiveKind.Box, WorldFromLocal = Affine3.FromTrs(new Double3(40, -9, -4), new Double3(20, 30, 0), new Double3(4, 4, 4)) },
            ],
        };
        (FilmBuffer cpu, FilmBuffer gpu) = RenderBoth(scene);
        AssertAgree(cpu, gpu, $"{kind} with primitives");
        int hits = 0;
        foreach (int id in cpu.InstanceId) if (id >= 0) hits++;
        Assert.True(hits > 10, $"only {hits} pixels see a primitive");
    }

    /// <summary>The other metrics and integrators the backend accepts, each on a bundled scene it suits.</summary>
    [Theory]
    [InlineData("kerr-disk", MetricKind.Schwarzschild, IntegratorKind.DOPRI5)]
    [InlineData("kerr-disk", MetricKind.KerrBL, IntegratorKind.DOPRI5)]
    [InlineData("kerr-disk", MetricKind.Kerr, IntegratorKind.RK4)]
    [InlineData("kerr-disk", MetricKind.Kerr, IntegratorKind.RKF45)]
    [InlineData("wormhole", MetricKind.Ellis, IntegratorKind.DOPRI5)]
    public void MetricAndIntegratorVariantsMatchTheCpuBackend(string name, MetricKind kind, IntegratorKind integrator)
    {
        SceneDescription scene = Scenes.Load(name, 24, 18);
        scene = scene with { Metric = scene.Metric! with { Kind = kind, Integrator = integrator } };
        (FilmBuffer cpu, FilmBuffer gpu) = RenderBoth(scene);
        AssertAgree(cpu, gpu, $"{name} as {kind} with {integrator}");
    }

    [Fact]
    public void JitteredSamplesUseTheCpuSeeds()
    {
        // spp > 1: each sample's sub-pixel offset comes from the per-pixel hash; a wrong seed or sample order changes the mean.
        SceneDescription scene = Scenes.Load("kerr-disk", 24, 24, spp: 3);
        (FilmBuffer cpu, FilmBuffer gpu) = RenderBoth(scene);
        AssertAgree(cpu, gpu, "kerr-disk spp 3");
        Assert.All(gpu.SampleCount, n => Assert.Equal(3, n));
    }

    [Fact]
    public void EveryOtherBundledSceneIsRefusedWithTheReason()
    {
        foreach (string name in Scenes.Names())
        {
            if (Array.IndexOf(SupportedNames, name) >= 0) continue;
            var e = Record.Exception(() => shared.Backend.RenderFrame(Scenes.Load(name, 8, 8), new RenderOptions(), new RenderStats()));
            Assert.True(e is ConfigRefusedException, $"{name}: not refused ({e?.GetType().Name})");
            var refused = (ConfigRefusedException)e!;
            Assert.StartsWith("gpu backend: ", refused.Message);
            Assert.EndsWith("render it with --backend core.", refused.Message);
        }
    }

    private (FilmBuffer Cpu, FilmBuffer Gpu) RenderBoth(SceneDescription scene)
    {
        var options = new RenderOptions { Threads = 2 };
        // The gpu backend reads the sky along each ray's centre: the CPU reference renders without ray footprints too.
        scene = scene with { Render = scene.Render with { Footprints = false } };
        FilmBuffer cpu = new CoreBackend().RenderFrame(scene, options, new RenderStats());
        FilmBuffer gpu = shared.Backend.RenderFrame(scene, options, new RenderStats());
        return (cpu, gpu);
    }

    private void AssertAgree(FilmBuffer cpu, FilmBuffer gpu, string what) => FilmAgreement.Assert(shared.Device, cpu, gpu, what);
}
