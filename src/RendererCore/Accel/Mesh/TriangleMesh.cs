using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// An immutable indexed triangle mesh in its own (object) space: vertex positions, three vertex indices per
/// triangle, optional per-vertex normals and UVs. The arrays are copied on construction.
/// </summary>
/// <remarks>
/// <para><b>Float storage, double math.</b> Positions are stored as float, as glTF and OBJ deliver them and as
/// Embree stores them: half the memory and bandwidth of double on the traversal hot path. Every float converts
/// to double exactly, so the BVH and the ray/triangle test work in double on exactly the stored triangle;
/// the only precision given up is the quantisation of the input (≈ 6·10⁻⁸ relative), which the source file
/// already imposed.</para>
/// <para><b>Bad data is data.</b> Out-of-range indices, NaN/∞ vertices and zero-area triangles do not throw:
/// <see cref="Classify"/> and <see cref="Validate()"/> report them and the BVH skips them. Only structural
/// misuse (array lengths that are not whole vertices/triangles) throws.</para>
/// </remarks>
public sealed class TriangleMesh
{
    private readonly float[] _positions;
    private readonly int[] _indices;
    private readonly float[] _normals;
    private readonly float[] _uvs;

    /// <param name="positions">x, y, z per vertex.</param>
    /// <param name="indices">Three vertex indices per triangle, counter-clockwise seen from the front.</param>
    /// <param name="normals">Empty, or x, y, z per vertex.</param>
    /// <param name="uvs">Empty, or u, v per vertex.</param>
    public TriangleMesh(ReadOnlySpan<float> positions, ReadOnlySpan<int> indices,
        ReadOnlySpan<float> normals = default, ReadOnlySpan<float> uvs = default)
    {
        if (positions.Length % 3 != 0) throw new ArgumentException("positions must hold x, y, z per vertex", nameof(positions));
        if (indices.Length % 3 != 0) throw new ArgumentException("indices must hold three per triangle", nameof(indices));
        int vertices = positions.Length / 3;
        if (!normals.IsEmpty && normals.Length != 3 * vertices)
            throw new ArgumentException($"normals must be empty or hold 3 × {vertices} values", nameof(normals));
        if (!uvs.IsEmpty && uvs.Length != 2 * vertices)
            throw new ArgumentException($"uvs must be empty or hold 2 × {vertices} values", nameof(uvs));
        _positions = LargeArrays.Copy(positions); // large meshes: 2 MiB pages, see LargeArrays
        _indices = LargeArrays.Copy(indices);
        _normals = normals.ToArray();
        _uvs = uvs.ToArray();
    }

    public int VertexCount => _positions.Length / 3;
    public int TriangleCount => _indices.Length / 3;
    public bool HasNormals => _normals.Length > 0;
    public bool HasUvs => _uvs.Length > 0;

    /// <summary>x, y, z per vertex.</summary>
    public ReadOnlySpan<float> Positions => _positions;
    /// <summary>Three vertex indices per triangle.</summary>
    public ReadOnlySpan<int> Indices => _indices;
    /// <summary>x, y, z per vertex, or empty.</summary>
    public ReadOnlySpan<float> Normals => _normals;
    /// <summary>u, v per vertex, or empty.</summary>
    public ReadOnlySpan<float> Uvs => _uvs;

    /// <summary>Vertex <paramref name="vertex"/> as an exact double vector.</summary>
    public Double3 GetVertex(int vertex) =>
        new(_positions[3 * vertex], _positions[3 * vertex + 1], _positions[3 * vertex + 2]);

    /// <summary>The three corners of <paramref name="triangle"/>; false (and zeros) when an index is out of range.</summary>
    public bool TryGetTriangle(int triangle, out Double3 v0, out Double3 v1, out Double3 v2)
    {
        int n = VertexCount;
        int i0 = _indices[3 * triangle], i1 = _indices[3 * triangle + 1], i2 = _indices[3 * triangle + 2];
        if ((uint)i0 >= (uint)n || (uint)i1 >= (uint)n || (uint)i2 >= (uint)n)
        {
            v0 = v1 = v2 = default;
            return false;
        }
        v0 = GetVertex(i0); v1 = GetVertex(i1); v2 = GetVertex(i2);
        return true;
    }

    /// <summary>Whether the BVH can use <paramref name="triangle"/>, or why not (first failing check in enum order).</summary>
    public TriangleStatus Classify(int triangle)
    {
        if (!TryGetTriangle(triangle, out Double3 v0, out Double3 v1, out Double3 v2)) return TriangleStatus.IndexOutOfRange;
        if (!v0.IsFinite() || !v1.IsFinite() || !v2.IsFinite()) return TriangleStatus.NonFiniteVertex;
        return Double3.Cross(v1 - v0, v2 - v0) == Double3.Zero ? TriangleStatus.Degenerate : TriangleStatus.Valid;
    }

    /// <summary>
    /// <see cref="Classify"/> for a triangle index known to be in range, reading through refs: the bounds checks of
    /// <see cref="TryGetTriangle"/> per corner had made validation 5 % of a BLAS build.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private TriangleStatus ClassifyUnchecked(int triangle)
    {
        ref int idx = ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(_indices), 3 * triangle);
        uint n = (uint)VertexCount;
        int i0 = idx, i1 = Unsafe.Add(ref idx, 1), i2 = Unsafe.Add(ref idx, 2);
        if ((uint)i0 >= n || (uint)i1 >= n || (uint)i2 >= n) return TriangleStatus.IndexOutOfRange;
        Double3 v0 = GetVertexUnchecked(i0), v1 = GetVertexUnchecked(i1), v2 = GetVertexUnchecked(i2);
        if (!v0.IsFinite() || !v1.IsFinite() || !v2.IsFinite()) return TriangleStatus.NonFiniteVertex;
        return Double3.Cross(v1 - v0, v2 - v0) == Double3.Zero ? TriangleStatus.Degenerate : TriangleStatus.Valid;
    }

    /// <summary><see cref="GetVertex"/> for an index known to be in range.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private Double3 GetVertexUnchecked(int vertex)
    {
        ref float p = ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(_positions), 3 * vertex);
        return new Double3(p, Unsafe.Add(ref p, 1), Unsafe.Add(ref p, 2));
    }

    /// <summary>Counts every problem in one pass; never throws.</summary>
    public MeshValidationReport Validate() => Validate(Span<int>.Empty);

    /// <summary>
    /// <see cref="Validate()"/>, also writing the indices of the valid triangles, ascending, into
    /// <paramref name="validTriangles"/> (which needs room for all of them unless empty).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)] // called once per build, loops over every triangle
    internal MeshValidationReport Validate(Span<int> validTriangles)
    {
        int valid = 0, badIndex = 0, nonFinite = 0, degenerate = 0;
        int firstBadIndex = -1, firstNonFinite = -1, firstDegenerate = -1;
        int triangles = TriangleCount;
        for (int t = 0; t < triangles; t++)
        {
            switch (ClassifyUnchecked(t))
            {
                case TriangleStatus.Valid:
                    if (!validTriangles.IsEmpty) validTriangles[valid] = t;
                    valid++;
                    break;
                case TriangleStatus.IndexOutOfRange: if (badIndex++ == 0) firstBadIndex = t; break;
                case TriangleStatus.NonFiniteVertex: if (nonFinite++ == 0) firstNonFinite = t; break;
                default: if (degenerate++ == 0) firstDegenerate = t; break;
            }
        }
        int badVertices = 0;
        for (int v = 0; v < VertexCount; v++)
            if (!GetVertexUnchecked(v).IsFinite()) badVertices++;
        return new MeshValidationReport(TriangleCount, valid, badIndex, nonFinite, degenerate, badVertices,
            firstBadIndex, firstNonFinite, firstDegenerate);
    }
}
