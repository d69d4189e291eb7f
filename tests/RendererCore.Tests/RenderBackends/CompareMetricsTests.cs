using System;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.RenderBackends;

public class CompareMetricsTests
{
    private const int W = 5, H = 3;

    /// <summary>A film with dyadic radiance in [0, 0.75] (exact in float, so offsets by 1/8 are exact too) and a hit mask.</summary>
    private static FilmBuffer Film(float offset = 0)
    {
        var f = new FilmBuffer(W, H);
        for (int i = 0; i < f.Radiance.Length; i++) f.Radiance[i] = (i % 7) / 8f + offset;
        for (int p = 0; p < W * H; p++) f.Termination[p] = (byte)(p % 3 == 0 ? TerminationCode.Hit : TerminationCode.Escaped);
        return f;
    }

    [Fact]
    public void IdenticalFilmsHaveZeroErrorAndInfinitePsnr()
    {
        var m = CompareMetrics.Of(Film(), Film());
        Assert.Equal(0, m.Rmse);
        Assert.Equal(0, m.MaxAbsDifference);
        Assert.Equal(double.PositiveInfinity, m.Psnr);
        Assert.Equal(0, m.HitMaskMismatches);
        Assert.Equal(W * H, m.Pixels);
        Assert.Empty(m.StageTimeRatio);
    }

    [Fact]
    public void AConstantOffsetGivesRmseMaxAndPsnrOfTheOffset()
    {
        const double d = 0.125; // every value stays in [0, 1], so the clamped PSNR sees the same offset
        var m = CompareMetrics.Of(Film((float)d), Film());
        // The films hold exact dyadic values, so the sums are exact and only the final sqrt/log10 round (≤ 1 ulp).
        Assert.Equal(d, m.Rmse, 15);
        Assert.Equal(d, m.MaxAbsDifference, 15);
        Assert.Equal(-20 * Math.Log10(d), m.Psnr, 12);
        Assert.Equal(0, m.HitMaskMismatches);
    }

    [Fact]
    public void PsnrClampsToTheDisplayRangeButRmseDoesNot()
    {
        FilmBuffer a = Film(), b = Film();
        for (int i = 0; i < a.Radiance.Length; i++) { a.Radiance[i] = 3; b.Radiance[i] = 2; } // both clamp to 1
        var m = CompareMetrics.Of(a, b);
        Assert.Equal(1, m.Rmse);
        Assert.Equal(double.PositiveInfinity, m.Psnr);
    }

    [Fact]
    public void OneFlippedHitIsOneMismatch()
    {
        FilmBuffer a = Film(), b = Film();
        b.Termination[4] = (byte)TerminationCode.Hit; // pixel 4 was Escaped
        b.Termination[7] = (byte)TerminationCode.MaxSteps; // Escaped → MaxSteps: still "no hit" on both sides
        Assert.Equal(1, CompareMetrics.Of(a, b).HitMaskMismatches);
    }

    [Fact]
    public void FilmsOfDifferentSizesAreRejected()
    {
        Assert.Throws<ArgumentException>(() => CompareMetrics.Of(Film(), new FilmBuffer(W, H + 1)));
        Assert.Throws<ArgumentException>(() => CompareMetrics.DifferenceImage(Film(), new FilmBuffer(W + 1, H)));
        Assert.Throws<ArgumentException>(() => CompareMetrics.DifferenceImage(new FilmBuffer(W + 1, H), Film()));
    }

    [Fact]
    public void DifferenceImageShowsMismatchesMagentaAndTheLargestDifferenceWhite()
    {
        FilmBuffer a = Film(), b = Film();
        a.Radiance[2 * 3 + 1] += 0.5f;                 // pixel 2: the largest difference (0.5) → white
        a.Radiance[5 * 3] += 0.25f;                    // pixel 5: half of it → t = 0.5 → (1, 0.5, 0) orange on the ramp
        b.Termination[1] = (byte)TerminationCode.Hit;  // pixel 1: hit mask differs → magenta despite equal radiance
        float[] rgb = CompareMetrics.DifferenceImage(a, b);
        float[] Pixel(int p) => rgb.Skip(p * 3).Take(3).ToArray();
        Assert.Equal(W * H * 3, rgb.Length);
        Assert.Equal([1f, 1f, 1f], Pixel(2));
        Assert.Equal([1f, 0.5f, 0f], Pixel(5));
        Assert.Equal([1f, 0f, 1f], Pixel(1));
        foreach (int p in Enumerable.Range(0, W * H).Except([1, 2, 5])) Assert.Equal([0f, 0f, 0f], Pixel(p));
    }

    [Fact]
    public void StageRatiosAreAOverBForStagesBothReported()
    {
        var sa = new RenderStats(); sa.AddStage("pass1", 6); sa.AddStage("onlyA", 1); sa.AddStage("zeroB", 1);
        var sb = new RenderStats(); sb.AddStage("pass1", 2); sb.AddStage("zeroB", 0);
        var m = CompareMetrics.Of(Film(), Film(), sa, sb);
        Assert.Equal(3, m.StageTimeRatio["pass1"]);
        Assert.Single(m.StageTimeRatio);
    }
}
