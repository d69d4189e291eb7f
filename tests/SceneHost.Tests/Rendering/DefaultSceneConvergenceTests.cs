using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Rendering;

/// <summary>The bundled default scene at its own settings is converged: a tighter tolerance changes no pixel visibly.</summary>
public class DefaultSceneConvergenceTests(ITestOutputHelper output)
{
    private static FilmBuffer Render(SceneDescription s) =>
        FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = 2 }, new RenderStats());

    /// <summary>
    /// Oracle: the same scene at DOPRI5 tolerance 1e-10 (1000× tighter). Bound: PSNR ≥ 40 dB (RMS error below 1 % of white,
    /// under one 8-bit step) and no pixel that hits geometry in one render and misses it in the other. Measured: 74.9 dB and 0
    /// mismatches at 160×90 (49.4 dB at 320×180, where single star pixels flip). The scene's former setting, RK4 at a
    /// fixed 0.04 step, must fail the same bound (measured 22.2 dB and 26 mismatches at 160×90): its first-order error where the ray crosses a lens
    /// rim (∇n jumps there) is the step artefact the bound exists to catch.
    /// </summary>
    [Fact]
    public void DefaultSceneMatchesATightToleranceReference()
    {
        SceneDescription scene = SceneLoading.Load(BundledScenes.Scene("default"));
        scene = scene with { Camera = scene.Camera with { Width = 160, Height = 90 } };
        Assert.Equal(IntegratorKind.DOPRI5, scene.Render.Integrator);
        FilmBuffer defaults = Render(scene);
        FilmBuffer reference = Render(scene with { Render = scene.Render with { Tolerance = 1e-10 } });
        FilmBuffer rk4 = Render(scene with { Render = scene.Render with { Integrator = IntegratorKind.RK4 } });
        CompareMetrics m = CompareMetrics.Of(defaults, reference), old = CompareMetrics.Of(rk4, reference);
        output.WriteLine($"defaults vs 1e-10: PSNR {m.Psnr:F1} dB, {m.HitMaskMismatches} hit-mask mismatches; RK4 at 0.04: PSNR {old.Psnr:F1} dB, {old.HitMaskMismatches} mismatches");
        Assert.True(m.Psnr >= 40 && m.HitMaskMismatches == 0, $"defaults: PSNR {m.Psnr} dB, {m.HitMaskMismatches} hit-mask mismatches");
        Assert.True(old.Psnr < 40, $"the bound does not tell RK4 at 0.04 from converged ({old.Psnr} dB)");
    }
}
