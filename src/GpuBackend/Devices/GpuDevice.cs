using System;
using System.Collections.Concurrent;
using ILGPU;
using ILGPU.Runtime;
using ILGPU.Runtime.CPU;
using ILGPU.Runtime.Cuda;

namespace XPrimeRay.GpuBackend.Devices;

/// <summary>
/// The ILGPU context and accelerator kernels run on: the first CUDA device when the machine has one, otherwise ILGPU's
/// CPU accelerator, which runs the same compiled kernels on CPU threads (so the backend works, and is tested, everywhere).
/// </summary>
public sealed class GpuDevice : IDisposable
{
    /// <summary>The one line printed when no CUDA device is found.</summary>
    public const string CpuFallbackNotice =
        "gpu backend: no CUDA device found; running the GPU kernels on ILGPU's CPU accelerator (same results, CPU speed)";

    public Context Context { get; }
    public Accelerator Accelerator { get; }

    /// <summary>True on a CUDA device, false on ILGPU's CPU accelerator.</summary>
    public bool IsCuda => Accelerator.AcceleratorType == AcceleratorType.Cuda;

    /// <summary>The accelerator's own name (the card's name on CUDA).</summary>
    public string Name => Accelerator.Name;

    /// <summary>Kernels compiled on this device, by their frame type (ILGPU compiles each once, on first use).</summary>
    internal ConcurrentDictionary<Type, Delegate> Kernels { get; } = new();

    private GpuDevice(Context context, Accelerator accelerator) { Context = context; Accelerator = accelerator; }

    /// <summary>
    /// Opens CUDA device 0 when present (unless <paramref name="forceCpu"/>), else the CPU accelerator, calling
    /// <paramref name="notice"/> with <see cref="CpuFallbackNotice"/> in that case.
    /// </summary>
    /// <remarks>
    /// CUDA kernels are compiled with <see cref="DeviceMathIntrinsics"/>: the double-precision exp, log, pow and trigonometry that
    /// PTX has no instruction for run as RendererCore's <c>DeviceMath</c> routines, so no CUDA toolkit (libdevice) is needed and
    /// <see cref="PtxCompiler"/> checks the same PTX on machines without a card. The CPU accelerator compiles with
    /// conservative inlining: ILGPU's default inlines the whole transport into one function, which took 115 s to compile
    /// the Kerr kernel on this project's loaded 2-core machine against 0.8 s conservatively, for the same results.
    /// </remarks>
    public static GpuDevice Open(Action<string>? notice = null, bool forceCpu = false)
    {
        if (!forceCpu && HasCudaDevice())
        {
            var cuda = Context.Create(builder => DeviceMathIntrinsics.Register(builder.Cuda()));
            try { return new GpuDevice(cuda, cuda.CreateCudaAccelerator(0)); }
            catch { cuda.Dispose(); throw; }
        }
        notice?.Invoke(CpuFallbackNotice);
        var cpu = Context.Create(builder => builder.CPU().Inlining(InliningMode.Conservative));
        try { return new GpuDevice(cpu, cpu.CreateCPUAccelerator(0)); }
        catch { cpu.Dispose(); throw; }
    }

    private static bool HasCudaDevice()
    {
        try
        {
            using var probe = Context.Create(builder => builder.Cuda());
            return probe.GetCudaDevices().Count > 0;
        }
        catch (Exception e) when (e is DllNotFoundException or TypeInitializationException or CudaException or NotSupportedException)
        {
            return false; // no driver library: no CUDA device
        }
    }

    public void Dispose()
    {
        Accelerator.Dispose();
        Context.Dispose();
    }
}
