using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>
/// A device buffer as RendererCore's <see cref="IValueList{T}"/>, with its own count (an empty list still needs a one-element
/// buffer behind it: ILGPU allocates no empty buffers).
/// </summary>
public readonly struct ViewValues<T>(ArrayView<T> view, int count) : IValueList<T> where T : unmanaged
{
    public ArrayView<T> View => view;
    public int Count => count;
    public T this[int i] => view[i];

    /// <summary>A buffer holding <paramref name="values"/> (one default element when empty) and its list.</summary>
    public static ViewValues<T> Upload(Accelerator accelerator, System.ReadOnlySpan<T> values, DeviceBuffers owner)
    {
        T[] data = values.Length > 0 ? values.ToArray() : new T[1];
        MemoryBuffer1D<T, Stride1D.Dense> buffer = owner.Keep(accelerator.Allocate1D(data));
        return new ViewValues<T>(buffer.View, values.Length);
    }
}
