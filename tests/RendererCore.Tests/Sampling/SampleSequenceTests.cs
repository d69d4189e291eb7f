using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Sampling;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Sampling;

public class SampleSequenceTests(ITestOutputHelper output)
{
    /// <summary>
    /// Low discrepancy, measured as what a renderer meets: the coverage of a pixel cut by a straight edge (random
    /// orientation and offset per pixel), estimated from N samples, against the exact area of the half-plane clipped to the
    /// pixel (polygon clipping and the shoelace formula). Independent samples converge as N^-½ (binomial); for half-planes
    /// no point set beats N^-¾ in mean square (Beck's isotropic-discrepancy bound), which a good 2-D sequence approaches.
    /// Over N = 16 → 1024 the fitted RMS exponent must be at least 0.7 for the film and the lens pairs, and the random
    /// reference, measured the same way, must sit near ½ (0.4–0.6), so the comparison has the right baseline.
    /// </summary>
    [Fact]
    public void EdgeCoverageConvergesFasterThanRandom()
    {
        const int Pixels = 400;
        int[] counts = [16, 1024];
        double[] film = new double[2]; double[] lens = new double[2]; double[] random = new double[2];
        for (int c = 0; c < 2; c++)
        {
            int n = counts[c];
            for (int p = 0; p < Pixels; p++)
            {
                ulong edge = Hashing.PixelSeed(p, 0, 1, 4242);
                double angle = 2 * Math.PI * Hashing.NextUnit(ref edge), offset = 0.6 * Hashing.NextUnit(ref edge) - 0.3;
                double nx = Math.Cos(angle), ny = Math.Sin(angle);
                double exact = ClippedArea(nx, ny, offset);
                bool Inside(double u, double v) => (u - 0.5) * nx + (v - 0.5) * ny < offset;
                int inFilm = 0, inLens = 0, inRandom = 0;
                ulong state = Hashing.PixelSeed(p, 5, c, 99);
                for (int s = 0; s < n; s++)
                {
                    (double u, double v, double lu, double lv) = SampleSequence.Sample(p % 20, p / 20, s, 12345);
                    if (Inside(u, v)) inFilm++;
                    if (Inside(lu, lv)) inLens++;
                    if (Inside(Hashing.NextUnit(ref state), Hashing.NextUnit(ref state))) inRandom++;
                }
                film[c] += Math.Pow(inFilm / (double)n - exact, 2);
                lens[c] += Math.Pow(inLens / (double)n - exact, 2);
                random[c] += Math.Pow(inRandom / (double)n - exact, 2);
            }
        }
        double Exponent(double[] sq) => Math.Log(Math.Sqrt(sq[0] / sq[1])) / Math.Log(counts[1] / (double)counts[0]);
        output.WriteLine($"RMS coverage error 16 → 1024 spp: film {Math.Sqrt(film[0] / Pixels):G3} → {Math.Sqrt(film[1] / Pixels):G3} (exponent {Exponent(film):F2}), "
            + $"lens exponent {Exponent(lens):F2}, independent random {Math.Sqrt(random[0] / Pixels):G3} → {Math.Sqrt(random[1] / Pixels):G3} (exponent {Exponent(random):F2})");
        Assert.True(Exponent(film) >= 0.7, $"film exponent {Exponent(film)}");
        Assert.True(Exponent(lens) >= 0.7, $"lens exponent {Exponent(lens)}");
        Assert.InRange(Exponent(random), 0.4, 0.6);
    }

    /// <summary>Area of {(u, v) ∈ [0, 1]² : (u − ½)nx + (v − ½)ny &lt; offset}: the unit square clipped by the half-plane.</summary>
    private static double ClippedArea(double nx, double ny, double offset)
    {
        (double X, double Y)[] square = [(0, 0), (1, 0), (1, 1), (0, 1)];
        var kept = new System.Collections.Generic.List<(double X, double Y)>();
        double F((double X, double Y) q) => (q.X - 0.5) * nx + (q.Y - 0.5) * ny - offset;
        for (int i = 0; i < 4; i++)
        {
            var a = square[i]; var b = square[(i + 1) % 4];
            double fa = F(a), fb = F(b);
            if (fa < 0) kept.Add(a);
            if ((fa < 0) != (fb < 0)) { double t = fa / (fa - fb); kept.Add((a.X + t * (b.X - a.X), a.Y + t * (b.Y - a.Y))); }
        }
        double area = 0;
        for (int i = 0; i < kept.Count; i++) { var a = kept[i]; var b = kept[(i + 1) % kept.Count]; area += a.X * b.Y - b.X * a.Y; }
        return Math.Abs(area) / 2;
    }

    [Fact]
    public void SamplesDependOnlyOnPixelIndexAndSeed()
    {
        Assert.Equal(SampleSequence.Sample(3, 4, 17, 9), SampleSequence.Sample(3, 4, 17, 9));
        Assert.NotEqual(SampleSequence.Sample(3, 4, 17, 9), SampleSequence.Sample(4, 3, 17, 9));
        Assert.NotEqual(SampleSequence.Sample(3, 4, 17, 9), SampleSequence.Sample(3, 4, 17, 10));
    }
}
