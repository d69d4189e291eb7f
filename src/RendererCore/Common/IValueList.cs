namespace XPrimeRay.RendererCore.Common;

/// <summary>
/// A read-only run of blittable values by index: a managed array on the CPU (<see cref="ArrayValues{T}"/>), a device
/// buffer view in a GPU kernel. Code generic over it (struct implementations only) is one copy for both.
/// </summary>
public interface IValueList<T> where T : unmanaged
{
    int Count { get; }
    T this[int i] { get; }
}

/// <summary>A managed array as an <see cref="IValueList{T}"/>.</summary>
public readonly struct ArrayValues<T>(T[] values) : IValueList<T> where T : unmanaged
{
    public int Count => values.Length;
    public T this[int i] => values[i];
}
