using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Fields;

public class CachedFieldGridTests
{
    private readonly ITestOutputHelper _out;
    public CachedFieldGridTests(ITestOutputHelper output) { _out = output; }

    // A smooth field over the whole grid: the fish-eye (support 6) sampled on [-1.5, 1.5]³ away from any edge,
    // with a rotated, non-uniformly scaled exponential bump added so the field is not radially symmetric.
    private static FieldSystem SmoothField() => TransportHarness.Snapshot(
        new FieldSourceDesc { Path = "a", Curve = FieldCurveType.MaxwellFishEye, Amplitude = 2, ProfileRadius = 1, ROuter = 6 },
        new FieldSourceDesc
        {
            Path = "b", Curve = FieldCurveType.Exponential, A = 0.5, B = 2, C = 0, Amplitude = 0.2, ROuter = 8,
            WorldFromLocal = Affine3.FromTrs(new Double3(0.3, -0.2, 0.1), new Double3(30, 40, 50), new Double3(1, 2, 0.7)),
        }).FieldSystem;

    private static readonly Aabb3 Region = new(new Double3(-1.5, -1.5, -1.5), new Double3(1.5, 1.5, 1.5));

    [Fact]
    public void TrilinearErrorIsSecondOrder()
    {
        FieldSystem field = SmoothField();
        // Node counts 17, 33, 65: the spacing halves exactly each time (9 nodes, h = 0.375, is not yet asymptotic:
        // its ratio to 17 is 3.27). Measured ratios 4.24 and 3.66 (the max over random probes adds a little noise).
        double[] errors = new double[3];
        for (int k = 0; k < 3; k++) errors[k] = CachedFieldGrid.Build(field, Region, 16 * (1 << k) + 1).MeasuredIndexError;
        _out.WriteLine($"measured index errors {string.Join(", ", Array.ConvertAll(errors, e => e.ToString("E3")))}");
        for (int k = 0; k + 1 < errors.Length; k++)
        {
            double ratio = errors[k] / errors[k + 1];
            // Trilinear interpolation error is (h²/8)·Σ ∂ᵢᵢn + O(h³): the ratio tends to 4, with O(h) deviations at
            // these steps; the float storage (≈1e-7) stays far below the finest error.
            Assert.InRange(ratio, 3.3, 4.7);
        }
    }

    [Fact]
    public void MeasuredErrorBoundsFreshProbes()
    {
        FieldSystem field = SmoothField();
        var grid = CachedFieldGrid.Build(field, Region, 33);
        var rng = new Random(99);
        double worst = 0;
        for (int i = 0; i < 20000; i++)
        {
            var p = Region.Min + Double3.Mul(Region.Extent, new Double3(rng.NextDouble(), rng.NextDouble(), rng.NextDouble()));
            worst = Math.Max(worst, Math.Abs(grid.Sample(p, out _) - field.IndexAt(p, out _)));
        }
        _out.WriteLine($"measured {grid.MeasuredIndexError:E3} from {grid.ErrorProbeCount} probes; {worst:E3} at 20000 fresh probes");
        // The error is a smooth bubble in each cell, (h²/8)Σ∂ᵢᵢn·(local shape), varying slowly from cell to cell, so
        // the max over 4096 random probes lands within a modest factor of the sup. 1.5 allows that sampling gap;
        // a measurement at the wrong points (e.g. only at nodes, where the error is 0) fails by orders of magnitude.
        Assert.True(worst <= 1.5 * grid.MeasuredIndexError, $"fresh probes see {worst:E3}, grid reports {grid.MeasuredIndexError:E3}");
        Assert.True(grid.MeasuredIndexError <= 1.5 * worst, "the reported error should not be wildly pessimistic either");
    }
}
