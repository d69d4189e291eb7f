namespace XPrimeRay.SceneHost.Farm;

/// <summary>The half-open range [<see cref="Start"/>, <see cref="End"/>) of rows or samples one part renders.</summary>
public readonly record struct PartRange(int Start, int End)
{
    public int Length => End - Start;

    /// <summary>
    /// Part <paramref name="index"/> of <paramref name="count"/> of <paramref name="total"/> items, contiguous and as even as
    /// whole items allow (⌊i·total/count⌋): the parts tile 0..total exactly, whatever machine computes them.
    /// </summary>
    public static PartRange Of(int index, int count, int total) =>
        new((int)((long)index * total / count), (int)((long)(index + 1) * total / count));
}
