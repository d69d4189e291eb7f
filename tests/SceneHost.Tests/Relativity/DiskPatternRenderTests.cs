using System;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// Disk patterns through the whole frame pipeline: a pattern that cannot change the emissivity (contrast 0) leaves every
/// film value bit for bit as without one; Core and Legacy agree bit for bit; and the bundled kerr-spiral-shot's frames
/// differ exactly on the disk as its observer time advances, while the sky and the shadow stay the same.
/// </summary>
public class DiskPatternRenderTests(ITestOutputHelper output)
{
    private static SceneDescription Load(string name, int? frame = null)
    {
        SceneDescription s = SceneLoading.Load(BundledScenes.Scene(name), frame);
        return s with { Camera = s.Camera with { Width = 48, Height = 36, SamplesPerPixel = 1 } };
    }

    private static FilmBuffer Render(SceneDescription scene, IRenderBackend? backend = null) =>
        (backend ?? new CoreBackend()).RenderFrame(scene, new RenderOptions { Threads = 2 }, new RenderStats());

    [Fact]
    public void ZeroContrastPatternLeavesTheFilmBitForBit()
    {
        SceneDescription plain = Load("kerr-disk");
        SceneDescription flat = plain with { Metric = plain.Metric! with { Disk = plain.Metric.Disk! with { Pattern = DiskPatternKind.Spiral, PatternContrast = 0, Time = 123 } } };
        FilmBuffer a = Render(plain), b = Render(flat);
        Assert.True(a.Radiance.AsSpan().SequenceEqual(b.Radiance), "a pattern of emissivity 1 changed the image");
        Assert.Contains(a.Termination, t => t == (byte)TerminationCode.Hit);
    }

    [Fact]
    public void CoreAndLegacyAgreeOnAPatternedDisk()
    {
        SceneDescription scene = Load("kerr-spiral-shot", 30);
        FilmBuffer core = Render(scene), legacy = Render(scene, new LegacyBackend());
        Assert.True(core.Radiance.AsSpan().SequenceEqual(legacy.Radiance), "Core and Legacy shade the pattern differently");
    }

    [Fact]
    public void TheBundledShotsDiskTurnsWhileTheRestStays()
    {
        FilmBuffer first = Render(Load("kerr-spiral-shot", 1)), later = Render(Load("kerr-spiral-shot", 13));
        int disk = 0, changed = 0, changedOffDisk = 0;
        for (int p = 0; p < first.Width * first.Height; p++)
        {
            bool hit = first.Termination[p] == (byte)TerminationCode.Hit;
            Assert.Equal(first.Termination[p], later.Termination[p]); // the geometry of the rays is the same at every time
            bool differs = Enumerable.Range(0, 3).Any(c => first.Radiance[3 * p + c] != later.Radiance[3 * p + c]);
            if (hit) disk++;
            if (differs) changed++;
            if (differs && !hit) changedOffDisk++;
        }
        output.WriteLine($"{disk} disk pixels, {changed} changed between frames 1 and 13, {changedOffDisk} of them off the disk");
        Assert.Equal(0, changedOffDisk);
        // 25 M of observer time turns the inner arms by Ω·Δt ≈ 0.26 rad: nearly every disk pixel's emissivity moves.
        Assert.True(changed > disk * 9 / 10, $"only {changed} of {disk} disk pixels changed");
    }
}
