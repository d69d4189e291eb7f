using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

public sealed class SymmetricIndexTests
{
    [Fact]
    public void SlotsEnumerateTheUpperTriangleRowByRow()
    {
        // Oracle: count the pairs (i ≤ j) in row-major order; (μ, ν) and (ν, μ) share the slot of (min, max).
        int slot = 0;
        for (int i = 0; i < 4; i++)
            for (int j = i; j < 4; j++, slot++)
            {
                Assert.Equal(slot, SymmetricIndex.Of(i, j));
                Assert.Equal(slot, SymmetricIndex.Of(j, i));
            }
        Assert.Equal(10, slot);
    }
}
