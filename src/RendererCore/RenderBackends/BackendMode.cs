namespace XPrimeRay.RendererCore.RenderBackends;

/// <summary>How a frame is executed (charter §2, §11).</summary>
public enum BackendMode : byte
{
    /// <summary>Pass-2 serialised on the calling thread through an IGeometryQueryProvider, as a host physics engine requires.</summary>
    Legacy = 0,
    /// <summary>Fully internal and parallel: the frame task graph.</summary>
    Core = 1,
    /// <summary>Two renders (backends or configurations) and their differences.</summary>
    Compare = 2,
    /// <summary>
    /// Kernels on a GPU through ILGPU (XPrimeRay.GpuBackend, which a program registers with
    /// <see cref="BackendSelector.Register"/>; RendererCore itself has no GPU dependency).
    /// </summary>
    Gpu = 3,
}
