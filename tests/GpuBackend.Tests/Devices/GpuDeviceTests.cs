using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Tests.Support;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Devices;

[Collection(DeviceCollection.Name)]
public sealed class GpuDeviceTests(SharedDevice shared)
{
    [Fact]
    public void WithoutCudaTheCpuAcceleratorIsChosenWithTheNotice()
    {
        // CUDA when present (no notice); otherwise the CPU accelerator, announced by exactly the one-line notice.
        if (shared.Device.IsCuda) Assert.Null(shared.Notice);
        else
        {
            Assert.Equal(GpuDevice.CpuFallbackNotice, shared.Notice);
            Assert.Equal(ILGPU.Runtime.AcceleratorType.CPU, shared.Device.Accelerator.AcceleratorType);
        }
        Assert.DoesNotContain('\n', GpuDevice.CpuFallbackNotice);
    }

    [Fact]
    public void ForcingTheCpuAcceleratorAnnouncesIt()
    {
        string? notice = null;
        using var cpu = GpuDevice.Open(n => notice = n, forceCpu: true);
        Assert.False(cpu.IsCuda);
        Assert.Equal(GpuDevice.CpuFallbackNotice, notice);
    }
}
