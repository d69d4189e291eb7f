using System;
using System.Reflection;
using ILGPU;
using ILGPU.Backends.EntryPoints;
using ILGPU.Backends.PTX;
using ILGPU.Runtime;
using ILGPU.Runtime.Cuda;

namespace XPrimeRay.GpuBackend.Devices;

/// <summary>
/// Compiles kernels to PTX text with ILGPU's <see cref="PTXBackend"/> directly, without a CUDA driver or device: the check
/// that every kernel the backend launches is accepted by the CUDA compiler path, run on machines without a card.
/// </summary>
/// <remarks>
/// The context registers <see cref="DeviceMathIntrinsics"/> exactly as <see cref="GpuDevice.Open"/> does for a CUDA device,
/// so the PTX checked here is the PTX a card would load (up to the architecture: sm_80 and ISA 7.1 here, the oldest
/// data-centre card with full-rate FP64 this backend targets). No NVVM (libdevice) is loaded, as on a CUDA device. It compiles
/// with conservative inlining (seconds rather than minutes per kernel); a CUDA context keeps ILGPU's default inlining, which
/// changes what is inlined, not which constructs must have a PTX form.
/// </remarks>
public sealed class PtxCompiler : IDisposable
{
    private static readonly MethodInfo ImplicitEntry = typeof(EntryPointDescription).GetMethod("FromImplicitlyGroupedKernel",
        BindingFlags.Static | BindingFlags.Public | BindingFlags.NonPublic, [typeof(MethodInfo)])
        ?? throw new MissingMethodException("ILGPU's EntryPointDescription.FromImplicitlyGroupedKernel (ILGPU 1.5.3 internal API) was not found");

    private readonly Context _context;
    private readonly PTXBackend _backend;

    public PtxCompiler(CudaArchitecture architecture, CudaInstructionSet instructionSet)
    {
        _context = Context.Create(builder => DeviceMathIntrinsics.Register(builder.Inlining(InliningMode.Conservative)));
        _backend = new PTXBackend(_context, architecture, instructionSet, null!); // no NVVM: libdevice is not used
    }

    /// <summary>sm_80 with PTX ISA 7.1.</summary>
    public PtxCompiler() : this(CudaArchitecture.SM_80, CudaInstructionSet.ISA_71) { }

    /// <summary>The PTX of the auto-grouped kernel <paramref name="kernel"/> (a static method whose first parameter is an index).</summary>
    /// <exception cref="Exception">ILGPU's own error when a construct in the kernel has no PTX form.</exception>
    public string Compile(MethodInfo kernel)
    {
        var entry = (EntryPointDescription)ImplicitEntry.Invoke(null, [kernel])!;
        var compiled = (PTXCompiledKernel)_backend.Compile(entry, KernelSpecialization.Empty);
        return compiled.PTXAssembly;
    }

    public void Dispose()
    {
        _backend.Dispose();
        _context.Dispose();
    }
}
