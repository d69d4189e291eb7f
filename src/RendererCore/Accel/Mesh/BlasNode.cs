using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// One 32-byte node of a <see cref="TriangleBvh"/>: a float box (exact, since every vertex is a float) and two
/// ints. A leaf (<see cref="Count"/> &gt; 0) owns triangle slots [LeftOrFirst, LeftOrFirst + Count); an interior
/// node has its children at LeftOrFirst and LeftOrFirst + 1, so two siblings share one 64-byte cache line
/// when the array is aligned.
/// </summary>
[StructLayout(LayoutKind.Sequential, Size = 32)]
public readonly struct BlasNode
{
    public readonly float MinX, MinY, MinZ;
    /// <summary>Interior: index of the left child (the right one follows it). Leaf: first triangle slot.</summary>
    public readonly int LeftOrFirst;
    public readonly float MaxX, MaxY, MaxZ;
    /// <summary>Triangles in a leaf; 0 marks an interior node.</summary>
    public readonly int Count;

    public BlasNode(float minX, float minY, float minZ, float maxX, float maxY, float maxZ, int leftOrFirst, int count)
    {
        MinX = minX; MinY = minY; MinZ = minZ; MaxX = maxX; MaxY = maxY; MaxZ = maxZ;
        LeftOrFirst = leftOrFirst; Count = count;
    }

    public bool IsLeaf => Count > 0;

    public Aabb3 Bounds => new(new Double3(MinX, MinY, MinZ), new Double3(MaxX, MaxY, MaxZ));
}
