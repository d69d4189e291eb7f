using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Large mesh arrays (the BLAS build's, the mesh's own copies, the importers' results) backed by 2 MiB pages where Linux
/// allows it: before the first touch, their whole 2 MiB-aligned extent is advised <c>MADV_HUGEPAGE</c>, so it is faulted
/// in 2 MiB at a time instead of 4 KiB. A cold BLAS build writes
/// about 80 MB of fresh arrays for a 400k-triangle mesh; on a virtual machine, whose page faults are expensive, their
/// 20,000 small-page faults had made the first build of a process three times as costly as a later one. Embree advises its
/// large allocations the same way. Elsewhere (another OS, transparent huge pages off) the advice is a no-op.
/// </summary>
public static partial class LargeArrays
{
    private const nuint HugePage = 2 << 20;
    private const int MadvHugePage = 14; // Linux <asm-generic/mman-common.h>
    private static bool _unavailable = !OperatingSystem.IsLinux();

    /// <summary>
    /// An uninitialised array, advised as above. Not pinned: large arrays live on the large-object heap, which is not
    /// compacted unless asked to (and a moved array only loses the advice); a pinned one would come from the pinned-object
    /// heap, whose freed memory later builds reused less readily (their best-of-5 one-thread build went 0.10 → 0.12 s CPU).
    /// </summary>
    public static T[] Allocate<T>(int length) where T : unmanaged
    {
        T[] array = GC.AllocateUninitializedArray<T>(length);
        Advise(array);
        return array;
    }

    /// <summary>A copy of <paramref name="source"/> in an array from <see cref="Allocate{T}"/>.</summary>
    internal static T[] Copy<T>(ReadOnlySpan<T> source) where T : unmanaged
    {
        T[] copy = Allocate<T>(source.Length);
        source.CopyTo(copy);
        return copy;
    }

    /// <summary>Advises the whole 2 MiB pages inside <paramref name="array"/>'s storage (not yet touched, where it is fresh).</summary>
    internal static unsafe void Advise<T>(T[] array) where T : unmanaged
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
