using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Fields;

/// <summary>
/// The CPU grid's row range maxima against the per-cell walk GPU kernels run (<see cref="CurvatureGridShape.MaxIn"/>, the
/// oracle; tolerance zero): random regions, from one cell to more than the grid, on grids whose row lengths are not powers
/// of two, give the same bits.
/// </summary>
public class CurvatureRangeMaxTests
{
    [Fact]
    public void RangeMaximaEqualThePerCellWalkBitForBit()
    {
        var rng = new Random(19);
        int nonZero = 0;
        for (int scene = 0; scene < 3; scene++)
        {
            SceneSnapshot s = SnapshotBuilder.Build(new XPrimeRay.RendererCore.Scene.SceneDescription { Fields = RandomFields.Scene(rng, 1 + rng.Next(3), spread: 3) });
            CurvatureBoundGrid grid = s.CurvatureGrid;
            Assert.True(grid.NX * grid.NY * grid.NZ > 1);
            var cells = new ArrayValues<double>(grid.Cells.ToArray());
            Aabb3 b = grid.Bounds;
            for (int i = 0; i < 1000; i++)
            {
                Double3 c = b.Min + Double3.Mul(new Double3(rng.NextDouble() * 1.4 - 0.2, rng.NextDouble() * 1.4 - 0.2, rng.NextDouble() * 1.4 - 0.2), b.Extent);
                Double3 half = b.Extent * (i % 3 == 0 ? 0.02 : rng.NextDouble() * 0.7);
                var region = new Aabb3(c - half, c + half);
                double expected = grid.Shape.MaxIn(in cells, in region), got = grid.MaxCurvatureIn(in region);
                Assert.Equal(BitConverter.DoubleToInt64Bits(expected), BitConverter.DoubleToInt64Bits(got));
                if (expected > 0) nonZero++;
            }
        }
        Assert.True(nonZero > 600, $"only {nonZero} regions met a field");
    }
}
