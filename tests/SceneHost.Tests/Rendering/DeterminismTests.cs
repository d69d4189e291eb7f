using System;
using System.IO;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Rendering;

/// <summary>
/// The image is a function of scene and seed only: any thread count gives the same bits (each pixel's sample stream
/// is hashed from pixel, sample index and seed, never drawn from a shared generator), and the seed really changes it.
/// </summary>
public class DeterminismTests
{
    private static (RenderOutcome Outcome, byte[] Png) Render(TempDirectory dir, string scene, int threads, int spp, ulong seed)
    {
        string png = dir.File($"{scene}-t{threads}-s{spp}-seed{seed}.png");
        RenderOutcome outcome = HeadlessRenderer.Run(new RenderRequest
        {
            ScenePath = BundledScenes.Scene(scene), OutputPng = png,
            Width = 48, Height = 27, SamplesPerPixel = spp, Seed = seed, Threads = threads,
        });
        return (outcome, File.ReadAllBytes(png));
    }

    [Theory]
    [InlineData("default", 1)]
    [InlineData("default", 4)]
    [InlineData("eaton", 4)] // adaptive DOPRI5 with rejected steps: per-ray controller state must not leak across rays
    public void ThreadCountDoesNotChangeOneBit(string scene, int spp)
    {
        using var dir = new TempDirectory();
        var one = Render(dir, scene, threads: 1, spp, seed: 11);
        var two = Render(dir, scene, threads: 2, spp, seed: 11);
        var four = Render(dir, scene, threads: 4, spp, seed: 11); // more threads than cores: other interleavings

        Assert.Equal(one.Png, two.Png);
        Assert.Equal(one.Png, four.Png);
        AssertBitEqual(one.Outcome.Film.Radiance, two.Outcome.Film.Radiance);
        AssertBitEqual(one.Outcome.Film.Radiance, four.Outcome.Film.Radiance);
        Assert.Equal(one.Outcome.Film.StepCount, two.Outcome.Film.StepCount);
        Assert.Equal(one.Outcome.Stats.Steps, two.Outcome.Stats.Steps);
        Assert.Equal(one.Outcome.Stats.Hits, four.Outcome.Stats.Hits);
    }

    [Fact]
    public void DifferentSeedsGiveDifferentImagesWithSeveralSamples()
    {
        using var dir = new TempDirectory();
        var a = Render(dir, "default", threads: 2, spp: 4, seed: 1);
        var b = Render(dir, "default", threads: 2, spp: 4, seed: 2);
        var aAgain = Render(dir, "default", threads: 2, spp: 4, seed: 1);

        AssertBitEqual(a.Outcome.Film.Radiance, aAgain.Outcome.Film.Radiance);
        // Jittered sample positions move with the seed; at edges (checker, silhouettes, lens rims) that changes the
        // pixel mean. A handful of differing pixels would already prove the point; demand a clear share of them.
        int differing = DifferingPixels(a.Outcome.Film.Radiance, b.Outcome.Film.Radiance);
        Assert.True(differing > 48 * 27 / 20, $"only {differing} of {48 * 27} pixels changed with the seed");
    }

    private static void AssertBitEqual(float[] expected, float[] actual)
    {
        Assert.Equal(expected.Length, actual.Length);
        for (int i = 0; i < expected.Length; i++)
            if (BitConverter.SingleToInt32Bits(expected[i]) != BitConverter.SingleToInt32Bits(actual[i]))
                Assert.Fail($"radiance[{i}] differs: {expected[i]:R} vs {actual[i]:R}");
    }

    private static int DifferingPixels(float[] a, float[] b)
    {
        int count = 0;
        for (int p = 0; p < a.Length / 3; p++)
            if (a[3 * p] != b[3 * p] || a[3 * p + 1] != b[3 * p + 1] || a[3 * p + 2] != b[3 * p + 2]) count++;
        return count;
    }
}
