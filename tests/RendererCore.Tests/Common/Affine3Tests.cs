using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Common;

public class Affine3Tests
{
    [Fact]
    public void InverseComposesToIdentity()
    {
        var m = Affine3.FromTrs(new Double3(1, -2, 3), new Double3(10, 20, 30), new Double3(2, 0.5, 3));
        var p = new Double3(0.3, -0.7, 1.1);
        Double3 back = m.Inverse().TransformPoint(m.TransformPoint(p));
        // 1e-12: a handful of double operations on O(1) values.
        Assert.True((back - p).Length() < 1e-12);
    }
}
