using System;
using System.Runtime.CompilerServices;
using System.Threading;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.RenderBackends;

namespace XPrimeRay.GpuBackend;

/// <summary>Links the GPU backend into a program: <see cref="BackendMode.Gpu"/> then renders on one device shared by the process.</summary>
public static class GpuBackendRegistration
{
    private static Lazy<GpuDevice>? _device;

    /// <summary>
    /// Registers the factory with <see cref="BackendSelector"/> (once per process; later calls keep the first registration, so
    /// the device and its compiled kernels are shared). The device opens on the first GPU render, not at start-up, and
    /// <paramref name="notice"/> gets <see cref="GpuDevice.CpuFallbackNotice"/> then if no CUDA device is found.
    /// </summary>
    public static void Register(Action<string>? notice)
    {
        var device = new Lazy<GpuDevice>(() => RuntimeFeature.IsDynamicCodeSupported
            ? GpuDevice.Open(notice)
            // ILGPU compiles kernels at run time through Reflection.Emit, which a Native AOT executable does not have.
            : throw new ConfigRefusedException("gpu backend: this is a Native AOT build (XPRIMERAY_NATIVE=1), which cannot compile " +
                "GPU kernels at run time; run the JIT build (./xprimeray without XPRIMERAY_NATIVE) for --backend gpu, or use --backend core."),
            LazyThreadSafetyMode.ExecutionAndPublication);
        if (Interlocked.CompareExchange(ref _device, device, null) is not null) return;
        BackendSelector.Register(BackendMode.Gpu, () => new GpuRenderBackend(device.Value));
    }
}
