using XPrimeRay.GpuBackend.Tests.Support;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Grin;

/// <summary>A cancelled GRIN frame keeps the bands whose Pass-2 finished, as the CPU backends keep the rows they finished.</summary>
[Collection(DeviceCollection.Name)]
public sealed class GrinCancellationTests(SharedDevice shared)
{
    [Fact]
    public void CancellingAfterTheFirstBandKeepsItsRows() =>
        // Launches of 40 rays hold two whole 16-pixel rows: the first band is rows 0–1.
        FirstLaunchCancellation.AssertKeepsRows(shared, Scenes.Load("default", 16, 8), new GpuRenderBackend(shared.Device) { GrinBatchRays = 40 }, rowsKept: 2);
}
