namespace XPrimeRay.RendererCore.Accel;

/// <summary>
/// Writes visited item indices into a caller's buffer and counts them all, snprintf-style: the count may exceed the
/// capacity, in which case only the first <c>capacity</c> were written. A pointer because net8.0 cannot pass a ref
/// struct (a Span holder) as a generic argument; callers pin a stackalloc'd span.
/// </summary>
internal unsafe struct CollectVisitor : IBvhVisitor
{
    private readonly int* _output;
    private readonly int _capacity;
    public int Count;

    public CollectVisitor(int* output, int capacity) { _output = output; _capacity = capacity; Count = 0; }

    public bool Visit(int itemIndex)
    {
        if (Count < _capacity) _output[Count] = itemIndex;
        Count++;
        return true;
    }
}
