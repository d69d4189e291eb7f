using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film.Footprints;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Film.Footprints;

/// <summary>
/// The checker's mean over a footprint box (<see cref="FilteredChecker"/>) against independent averages: the per-axis
/// closed form where the box follows the cell axes (the mean of a product of separable square waves is the product of
/// their means), and a brute-force grid of point lookups where it is skewed.
/// </summary>
public class FilteredCheckerTests(ITestOutputHelper output)
{
    private const double Scale = 0.25;

    private static double Odd(Double3 p, Double3 a, Double3 b) => FilteredChecker.OddWeight(p, new SurfaceFootprint(a, b, 1), Scale);

    /// <summary>
    /// Boxes on the three axis planes with edges along the cell axes, from a tenth of a cell to three cells a side, at
    /// random centres: the exact per-axis closed form (<see cref="FilteredChecker.OddWeight(Double3, Double3, double)"/>)
    /// is the oracle. Both edge orders must match it to rounding (1e-12: sums of at most a few hundred signed lengths of
    /// order 1). The old rule (2 midpoint lines across a box 0.3 cells wide) erred by up to ¼ here.
    /// </summary>
    [Fact]
    public void AxisAlignedBoxesMatchTheSeparableClosedForm()
    {
        var random = new Random(15);
        double worst = 0;
        for (int trial = 0; trial < 300; trial++)
        {
            int normal = trial % 3;
            Double3 p = new(random.NextDouble() * 4 - 2, random.NextDouble() * 4 - 2, random.NextDouble() * 4 - 2);
            double sa = Scale * (0.1 + 2.9 * random.NextDouble()), sb = Scale * (0.1 + 2.9 * random.NextDouble());
            Double3 a = normal == 0 ? new Double3(0, sa, 0) : new Double3(sa, 0, 0);
            Double3 b = normal == 2 ? new Double3(0, sb, 0) : new Double3(0, 0, sb);
            double exact = FilteredChecker.OddWeight(p, (Double3.Abs(a) + Double3.Abs(b)) * 0.5, Scale);
            worst = Math.Max(worst, Math.Max(Math.Abs(Odd(p, a, b) - exact), Math.Abs(Odd(p, b, a) - exact)));
        }
        output.WriteLine($"worst difference from the closed form over 300 boxes, both edge orders: {worst:E2}");
        Assert.True(worst < 1e-12, $"axis-aligned box mean off by {worst:E2}");
    }

    /// <summary>
    /// Skewed boxes in 3-D (random edges up to 1.5 cells): a 512 × 512 midpoint grid of point lookups is the reference.
    /// The filter is exact for any parallelogram, so the residual is the grid's: the grid cells the box's cell boundaries
    /// cut, whose errors have both signs (a 2048² grid moved these references by at most 3.2e-5). Bound 1e-3. Measured:
    /// 1.2e-4. Cutting only where the line's ends cross boundaries, with 4 midpoint lines per cell between, erred by 1.9e-2.
    /// </summary>
    [Fact]
    public void SkewedBoxesMatchABruteForceAverage()
    {
        var random = new Random(1515);
        const int n = 512;
        double worst = 0;
        for (int trial = 0; trial < 12; trial++)
        {
            Double3 p = new(random.NextDouble() * 4 - 2, random.NextDouble() * 4 - 2, random.NextDouble() * 4 - 2);
            Double3 a = Edge(random), b = Edge(random);
            double sum = 0;
            for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
            {
                Double3 q = p + a * ((i + 0.5) / n - 0.5) + b * ((j + 0.5) / n - 0.5);
                sum += FilteredChecker.OddWeight(q, default(Double3), Scale);
            }
            worst = Math.Max(worst, Math.Abs(Odd(p, a, b) - sum / ((double)n * n)));
        }
        output.WriteLine($"skewed boxes: worst {worst:E2} from the {n}² grid");
        Assert.True(worst < 1e-3, $"skewed box mean off by {worst:E2}");

        static Double3 Edge(Random r) => new Double3(r.NextDouble() - 0.5, r.NextDouble() - 0.5, r.NextDouble() - 0.5) * (3 * Scale);
    }
}
