using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Fields;

/// <summary>The curvature grid's per-cell Kmax must bound |∇n|/n at every point of the cell (brute-force sampling).</summary>
public class CurvatureBoundGridTests
{
    private readonly ITestOutputHelper _out;
    public CurvatureBoundGridTests(ITestOutputHelper output) { _out = output; }

    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void DenseSamplesNeverExceedTheirCellsBound(bool sparse)
    {
        var rng = new Random(sparse ? 77 : 7);
        double worstRatio = 0;
        long samples = 0;
        for (int scene = 0; scene < 6; scene++)
        {
            FieldSourceDesc[] fields = sparse
                ? RandomFields.Scene(rng, 2 + rng.Next(3), spread: 5, minSize: 0.15, maxSize: 0.5)
                : RandomFields.Scene(rng, 1 + rng.Next(3));
            SceneSnapshot snapshot = TransportHarness.Snapshot(fields);
            FieldSystem field = snapshot.FieldSystem;
            CurvatureBoundGrid grid = snapshot.CurvatureGrid;
            Assert.True(grid.NX > 0);
            for (int iz = 0; iz < grid.NZ; iz++)
            for (int iy = 0; iy < grid.NY; iy++)
            for (int ix = 0; ix < grid.NX; ix++)
            {
                Double3 origin = grid.Bounds.Min + Double3.Mul(new Double3(ix, iy, iz), grid.CellSize);
                double bound = grid.MaxCurvatureIn(new Aabb3(origin + grid.CellSize * 0.5, origin + grid.CellSize * 0.5));
                // 8 uniform random points per cell (≈ 1e5 per scene), plus the cell centre.
                for (int k = 0; k < 9; k++)
                {
                    var f = k == 0 ? new Double3(0.5, 0.5, 0.5) : new Double3(rng.NextDouble(), rng.NextDouble(), rng.NextDouble());
                    double n = field.IndexAt(origin + Double3.Mul(f, grid.CellSize), out Double3 g);
                    double kappa = g.Length() / n;
                    samples++;
                    if (kappa > 0) worstRatio = Math.Max(worstRatio, kappa / Math.Max(bound, 1e-300));
                    // No slack: the bound must hold outright (it already carries its own 1.25 safety factor).
                    Assert.True(kappa <= bound, $"scene {scene} cell ({ix},{iy},{iz}): |∇n|/n = {kappa:E4} > Kmax {bound:E4}");
                }
            }
        }
        _out.WriteLine($"{(sparse ? "sparse" : "dense")}: {samples} samples, worst (|∇n|/n)/Kmax = {worstRatio:F4}");
    }
}
