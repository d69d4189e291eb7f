using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Large BLAS arrays (the build's and the mesh's own copies) backed by 2 MiB pages where Linux allows it: before the first touch, their whole 2 MiB-aligned
/// extent is advised <c>MADV_HUGEPAGE</c>, so it is faulted in 2 MiB at a time instead of 4 KiB. A cold BLAS build writes
/// about 80 MB of fresh arrays for a 400k-triangle mesh; on a virtual machine, whose page faults are expensive, their
/// 20,000 small-page faults had made the first build of a process three times as costly as a later one. Embree advises its
/// large allocations the same way. Elsewhere (another OS, transparent huge pages off) the advice is a no-op.
/// </summary>
internal static partial class LargeArrays
{
    private const nuint HugePage = 2 << 20;
    private const int MadvHugePage = 14; // Linux <asm-generic/mman-common.h>
    private static bool _unavailable = !OperatingSystem.IsLinux();

    /// <summary>An uninitialised, pinned array (so its pages stay where they were advised), advised as above.</summary>
    public static T[] Allocate<T>(int length) where T : unmanaged
    {
        T[] array = GC.AllocateUninitializedArray<T>(length, pinned: true);
        Advise(array);
        return array;
    }

    /// <summary>A copy of <paramref name="source"/> in an array from <see cref="Allocate{T}"/> (small ones as plain arrays).</summary>
    public static T[] Copy<T>(ReadOnlySpan<T> source) where T : unmanaged
    {
        if (source.Length * Unsafe.SizeOf<T>() < 2 * (int)HugePage) return source.ToArray();
        T[] copy = Allocate<T>(source.Length);
        source.CopyTo(copy);
        return copy;
    }

    /// <summary>Advises the whole 2 MiB pages inside <paramref name="array"/>'s storage (not yet touched, where it is fresh).</summary>
    public static unsafe void Advise<T>(T[] array) where T : unmanaged
    {
        nuint bytes = (nuint)array.Length * (nuint)sizeof(T);
        if (_unavailable || bytes < 2 * HugePage) return;
        nuint start = (nuint)Unsafe.AsPointer(ref MemoryMarshal.GetArrayDataReference(array));
        nuint first = (start + HugePage - 1) & ~(HugePage - 1), end = (start + bytes) & ~(HugePage - 1);
        try
        {
            if (end > first) _ = MAdvise(first, end - first, MadvHugePage); // a refusal (EINVAL: THP off) costs nothing
        }
        catch (Exception e) when (e is DllNotFoundException or EntryPointNotFoundException)
        {
            _unavailable = true;
        }
    }

    [LibraryImport("libc", EntryPoint = "madvise")]
    private static partial int MAdvise(nuint address, nuint length, int advice);
}
