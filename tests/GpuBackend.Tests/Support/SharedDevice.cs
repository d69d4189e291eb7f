using System;
using XPrimeRay.GpuBackend.Devices;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Support;

/// <summary>One device (CUDA when present, else ILGPU's CPU accelerator) and backend for the whole test run: kernels compile once.</summary>
public sealed class SharedDevice : IDisposable
{
    public string? Notice { get; private set; }
    public GpuDevice Device { get; }
    public GpuRenderBackend Backend { get; }

    public SharedDevice()
    {
        Device = GpuDevice.Open(n => Notice = n);
        Backend = new GpuRenderBackend(Device);
    }

    public void Dispose() => Device.Dispose();
}

[CollectionDefinition(Name)]
public sealed class DeviceCollection : ICollectionFixture<SharedDevice>
{
    public const string Name = "gpu device";
}
