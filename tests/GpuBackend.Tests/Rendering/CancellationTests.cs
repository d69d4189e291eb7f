using XPrimeRay.GpuBackend.Tests.Support;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Rendering;

/// <summary>A cancelled frame keeps the rows whose every sample was traced, as the CPU backends do.</summary>
[Collection(DeviceCollection.Name)]
public sealed class CancellationTests(SharedDevice shared)
{
    [Fact]
    public void CancellingAfterTheFirstBatchKeepsItsRows() =>
        // Batches of 2.5 rows: after the first, rows 0–1 are complete and row 2 is half traced.
        FirstLaunchCancellation.AssertKeepsRows(shared, Scenes.Load("kerr-disk", 16, 8), new GpuRenderBackend(shared.Device) { BatchRays = 40 }, rowsKept: 2);
}
