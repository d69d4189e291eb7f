using System;
using System.Buffers;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// The bottom-level acceleration structure over one <see cref="TriangleMesh"/>: a binned-SAH binary BVH of
/// 32-byte <see cref="BlasNode"/>s with triangle corners copied into leaf-slot order (struct-of-arrays groups of four
/// slots, <see cref="WatertightBatch"/>), the eight-wide tree collapsed from it (<see cref="WideBvh"/>), and watertight,
/// allocation-free queries on bounded segments A→B (t ∈ [0, 1]).
/// </summary>
/// <remarks>
/// <para><b>Contents.</b> Only <see cref="TriangleStatus.Valid"/> triangles enter the tree; the others are
/// counted in <see cref="Validation"/> and never reported.</para>
/// <para><b>Exactness.</b> <see cref="ClosestHit"/> returns what a brute-force loop of
/// <see cref="WatertightTriangle.Intersect(Double3, Double3, TriangleMesh, int, double, out double, out double, out double)"/>
/// over all triangles would, keeping the smallest t and, among equal t, the lowest triangle index: boxes are
/// grown conservatively (<see cref="SlabTest"/>), so no accepted triangle is culled. <see cref="AnyHit"/> is
/// true iff that loop finds any hit. <see cref="QueryCapsule{TVisitor}"/> reports exactly the triangles whose
/// box passes <see cref="Aabb3.OverlapsSegment"/>.</para>
/// <para><b>Traversal.</b> <see cref="ClosestHit"/> and <see cref="AnyHit"/> walk the wide tree (eight boxes per SIMD
/// test, four triangles per SIMD test; the same answers). The binary walks (<see cref="QueryCapsule{TVisitor}"/>, and
/// the reference walks the wide tree is tested against) take the near child first (smaller entry t), push the other on
/// a fixed stack of <see cref="MaxDepth"/> entries with its entry t, and skip it on pop once a closer hit is known.</para>
/// </remarks>
public sealed class TriangleBvh
{
    /// <summary>Upper bound on leaf depth (root = 0) and the traversal stack size.</summary>
    public const int MaxDepth = 64;
    /// <summary>Most triangles in one leaf.</summary>
    public const int MaxLeafSize = 8;
    /// <summary>Nodes with at most this many triangles are always leaves.</summary>
    public const int MinLeafSize = 1;

    private readonly BlasNode[] _nodes;
    private readonly float[] _corners;   // leaf-slot corners v0, v1, v2 in WatertightBatch groups of four slots
    private readonly int[] _slotTriangle;
    private readonly double _scale;
    private readonly WideBvh? _wide; // null only when the mesh is empty or has more than WideBvh.MaxSlots triangles

    private TriangleBvh(TriangleMesh mesh, BlasNode[] nodes, float[] corners, int[] slotTriangle, int depth,
        MeshValidationReport validation)
    {
        Mesh = mesh;
        _nodes = nodes;
        _corners = corners;
        _slotTriangle = slotTriangle;
        Depth = depth;
        Validation = validation;
        Bounds = nodes.Length > 0 ? nodes[0].Bounds : Aabb3.Empty;
        _scale = nodes.Length > 0 ? Math.Max(Bounds.Min.MaxAbsComponent(), Bounds.Max.MaxAbsComponent()) : 0;
        if (nodes.Length > 0 && slotTriangle.Length <= WideBvh.MaxSlots)
            _wide = WideBvhCollapse.Build(nodes, corners, slotTriangle, _scale);
    }

    /// <summary>Builds the BLAS; the tree is identical for every <see cref="TriangleBvhBuildOptions"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)] // called once per mesh, loops over every triangle
    public static TriangleBvh Build(TriangleMesh mesh, TriangleBvhBuildOptions? options = null)
    {
        options ??= TriangleBvhBuildOptions.Default;
        int[] scratch = ArrayPool<int>.Shared.Rent(Math.Max(1, mesh.TriangleCount));
        MeshValidationReport report;
        (BlasNode[] Nodes, int[] SlotTriangles, int Depth) tree;
        try
        {
            report = mesh.Validate(scratch.AsSpan(0, mesh.TriangleCount));
            tree = TriangleBvhBuilder.Build(mesh.Positions, mesh.Indices, scratch.AsSpan(0, report.ValidCount), options);
        }
        finally
        {
            ArrayPool<int>.Shared.Return(scratch);
        }
        (BlasNode[] nodes, int[] slotTriangle, int depth) = tree;
        int n = slotTriangle.Length;

        float[] groups = LargeArrays.Allocate<float>(WatertightBatch.FloatsFor(n)); // WriteCornerGroups writes every element
        WriteCornerGroups(mesh.Positions, mesh.Indices, slotTriangle, groups);
        return new TriangleBvh(mesh, nodes, groups, slotTriangle, depth, report);
    }

    /// <summary>
    /// Writes the corners of every leaf slot into <see cref="WatertightBatch"/> groups of four slots, and zeros in the spare
    /// lanes of the last group (finite, though never tested: queries mask them off). One group at a time, through refs:
    /// computing <see cref="WatertightBatch.IndexOf"/> per float with bounds checks had cost 8 % of a build.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)] // called once per build, loops over every triangle
    private static void WriteCornerGroups(ReadOnlySpan<float> positions, ReadOnlySpan<int> indices, int[] slotTriangle, float[] groups)
    {
        int n = slotTriangle.Length;
        ref float pos = ref MemoryMarshal.GetReference(positions);
        ref int idx = ref MemoryMarshal.GetReference(indices);
        ref int slots = ref MemoryMarshal.GetArrayDataReference(slotTriangle);
        for (int g = 0; 4 * g < n; g++)
        {
            ref float group = ref groups[WatertightBatch.IndexOf(4 * g, 0)]; // checked once per group: the group's 36 floats follow
            for (int lane = 0; lane < 4; lane++)
            {
                int s = 4 * g + lane;
                if (s >= n)
                {
                    for (int k = 0; k < 9; k++) Unsafe.Add(ref group, 4 * k + lane) = 0;
                    continue;
                }
                // Indices were validated (Validate), so every read below is in range.
                int t = Unsafe.Add(ref slots, s);
                for (int c = 0; c < 3; c++)
                {
                    ref float v = ref Unsafe.Add(ref pos, 3 * Unsafe.Add(ref idx, 3 * t + c));
                    Unsafe.Add(ref group, 12 * c + lane) = v;
                    Unsafe.Add(ref group, 12 * c + 4 + lane) = Unsafe.Add(ref v, 1);
                    Unsafe.Add(ref group, 12 * c + 8 + lane) = Unsafe.Add(ref v, 2);
                }
            }
        }
    }

    /// <summary>The mesh this BLAS indexes (triangle indices in hits refer to it).</summary>
    public TriangleMesh Mesh { get; }
    /// <summary>What <see cref="TriangleMesh.Validate()"/> reported at build time; skipped triangles are not in the tree.</summary>
    public MeshValidationReport Validation { get; }
    /// <summary>Depth of the deepest leaf (root = 0), ≤ <see cref="MaxDepth"/>.</summary>
    public int Depth { get; }
    /// <summary>Box of every valid triangle (empty if none).</summary>
    public Aabb3 Bounds { get; }
    /// <summary>Packed nodes, root at 0; empty when the mesh has no valid triangle.</summary>
    public ReadOnlySpan<BlasNode> Nodes => _nodes;
    /// <summary>Mesh triangle index of every leaf slot.</summary>
    public ReadOnlySpan<int> TriangleOrder => _slotTriangle;

    /// <summary>Leaf-slot corners in <see cref="WatertightBatch"/> groups of four slots (with <see cref="Nodes"/> and <see cref="TriangleOrder"/>, the flat arrays device kernels upload).</summary>
    internal ReadOnlySpan<float> CornerGroups => _corners;

    /// <summary>The mesh scale the slab test's pad is relative to (max |coordinate| of <see cref="Bounds"/>).</summary>
    internal double Scale => _scale;

    /// <summary>The eight-wide tree the straight-segment queries run on (null for an empty mesh).</summary>
    internal WideBvh? Wide => _wide;

    /// <summary>
    /// The first hit on the segment a→b (smallest t ∈ [0, 1], ties to the lowest triangle index), both faces.
    /// Runs on the eight-wide tree collapsed from <see cref="Nodes"/> (bit-identical to <see cref="ClosestHitBinary"/>).
    /// </summary>
    public bool ClosestHit(Double3 a, Double3 b, out MeshHit hit)
    {
        if (_wide is not null) return _wide.ClosestHit(a, b, out hit);
        return ClosestHitBinary(a, b, out hit);
    }

    /// <summary>
    /// The corners of <paramref name="hit"/>'s triangle, the values <see cref="TriangleMesh.TryGetTriangle"/> gives: read from
    /// the leaf slot the hit was found in where the hit knows it (those corners were just tested, so they are in cache;
    /// the mesh's index and position arrays are not), from the mesh otherwise. False (and zeros) for an index out of range.
    /// </summary>
    public bool Corners(in MeshHit hit, out Double3 v0, out Double3 v1, out Double3 v2)
    {
        int slot = hit.SlotPlusOne - 1;
        if ((uint)slot >= (uint)_slotTriangle.Length || _slotTriangle[slot] != hit.Triangle) return Mesh.TryGetTriangle(hit.Triangle, out v0, out v1, out v2);
        float[] g = _corners;
        v0 = new Double3(g[WatertightBatch.IndexOf(slot, 0)], g[WatertightBatch.IndexOf(slot, 1)], g[WatertightBatch.IndexOf(slot, 2)]);
        v1 = new Double3(g[WatertightBatch.IndexOf(slot, 3)], g[WatertightBatch.IndexOf(slot, 4)], g[WatertightBatch.IndexOf(slot, 5)]);
        v2 = new Double3(g[WatertightBatch.IndexOf(slot, 6)], g[WatertightBatch.IndexOf(slot, 7)], g[WatertightBatch.IndexOf(slot, 8)]);
        return true;
    }

    /// <summary>Whether the segment a→b hits any triangle (t ∈ [0, 1]); stops at the first one found.</summary>
    public bool AnyHit(Double3 a, Double3 b) => _wide is not null ? _wide.AnyHit(a, b) : AnyHitBinary(a, b);

    /// <summary><see cref="ClosestHit"/> by a walk of the binary <see cref="Nodes"/> (the reference the wide tree is tested against).</summary>
    [SkipLocalsInit]
    internal bool ClosestHitBinary(Double3 a, Double3 b, out MeshHit hit)
    {
        hit = default;
        if (_nodes.Length == 0) return false;
        var slab = new SlabTest(a, b, _scale);
        var seg = new WatertightSegment(a, b);
        ref BlasNode nodes = ref MemoryMarshal.GetArrayDataReference(_nodes);
        ref float corners = ref MemoryMarshal.GetArrayDataReference(_corners);
        if (!slab.Hit(ref nodes, 1.0, out _)) return false;

        Span<int> stackNode = stackalloc int[MaxDepth];
        Span<double> stackT = stackalloc double[MaxDepth];
        int sp = 0, current = 0;
        double best = 1.0, bu = 0, bv = 0;
        int bestTri = -1;
        while (true)
        {
            ref BlasNode node = ref Unsafe.Add(ref nodes, current);
            if (node.Count > 0)
            {
                int end = node.LeftOrFirst + node.Count;
                for (int s = node.LeftOrFirst; s < end; s++)
                {
                    if (!seg.Intersect(ref Unsafe.Add(ref corners, WatertightBatch.IndexOf(s, 0)), 4, best, out double t, out double u, out double v)) continue;
                    int tri = _slotTriangle[s];
                    if (t < best || bestTri < 0 || tri < bestTri) { best = t; bu = u; bv = v; bestTri = tri; }
                }
            }
            else
            {
                int left = node.LeftOrFirst;
                bool hitL = slab.Hit(ref Unsafe.Add(ref nodes, left), best, out double tl);
                bool hitR = slab.Hit(ref Unsafe.Add(ref nodes, left + 1), best, out double tr);
                if (hitL && hitR)
                {
                    bool rightFirst = tr < tl;
                    stackNode[sp] = rightFirst ? left : left + 1;
                    stackT[sp++] = rightFirst ? tl : tr;
                    current = rightFirst ? left + 1 : left;
                    continue;
                }
                if (hitL) { current = left; continue; }
                if (hitR) { current = left + 1; continue; }
            }
            while (true)
            {
                if (sp == 0)
                {
                    if (bestTri < 0) return false;
                    hit = new MeshHit(bestTri, best, bu, bv);
                    return true;
                }
                --sp;
                if (stackT[sp] <= best) { current = stackNode[sp]; break; }
            }
        }
    }

    /// <summary><see cref="AnyHit"/> by a walk of the binary <see cref="Nodes"/>.</summary>
    [SkipLocalsInit]
    internal bool AnyHitBinary(Double3 a, Double3 b)
    {
        if (_nodes.Length == 0) return false;
        var slab = new SlabTest(a, b, _scale);
        var seg = new WatertightSegment(a, b);
        ref BlasNode nodes = ref MemoryMarshal.GetArrayDataReference(_nodes);
        ref float corners = ref MemoryMarshal.GetArrayDataReference(_corners);
        if (!slab.Hit(ref nodes, 1.0, out _)) return false;

        Span<int> stack = stackalloc int[MaxDepth];
        int sp = 0, current = 0;
        while (true)
        {
            ref BlasNode node = ref Unsafe.Add(ref nodes, current);
            if (node.Count > 0)
            {
                int end = node.LeftOrFirst + node.Count;
                for (int s = node.LeftOrFirst; s < end; s++)
                    if (seg.Intersect(ref Unsafe.Add(ref corners, WatertightBatch.IndexOf(s, 0)), 4, 1.0, out _, out _, out _)) return true;
            }
            else
            {
                int left = node.LeftOrFirst;
                bool hitL = slab.Hit(ref Unsafe.Add(ref nodes, left), 1.0, out double tl);
                bool hitR = slab.Hit(ref Unsafe.Add(ref nodes, left + 1), 1.0, out double tr);
                if (hitL && hitR)
                {
                    bool rightFirst = tr < tl;
                    stack[sp++] = rightFirst ? left : left + 1;
                    current = rightFirst ? left + 1 : left;
                    continue;
                }
                if (hitL) { current = left; continue; }
                if (hitR) { current = left + 1; continue; }
            }
            if (sp == 0) return false;
            current = stack[--sp];
        }
    }

    /// <summary>
    /// Broadphase for curved segments: visits every valid triangle whose box, grown by <paramref name="radius"/>,
    /// meets the segment a→b (<see cref="Aabb3.OverlapsSegment"/>) — a superset of the triangles the capsule
    /// touches. Depth first, left child first; each triangle at most once.
    /// </summary>
    /// <returns>False if the visitor stopped the query early.</returns>
    [SkipLocalsInit]
    public bool QueryCapsule<TVisitor>(Double3 a, Double3 b, double radius, ref TVisitor visitor)
        where TVisitor : struct, IBvhVisitor
    {
        if (_nodes.Length == 0 || !_nodes[0].Bounds.OverlapsSegment(a, b, radius)) return true;
        Span<int> stack = stackalloc int[MaxDepth];
        int sp = 0, current = 0;
        while (true)
        {
            ref readonly BlasNode node = ref _nodes[current];
            if (node.Count > 0)
            {
                int end = node.LeftOrFirst + node.Count;
                for (int s = node.LeftOrFirst; s < end; s++)
                    if (SlotBox(s).OverlapsSegment(a, b, radius) && !visitor.Visit(_slotTriangle[s])) return false;
            }
            else
            {
                int left = node.LeftOrFirst;
                bool hitL = _nodes[left].Bounds.OverlapsSegment(a, b, radius);
                bool hitR = _nodes[left + 1].Bounds.OverlapsSegment(a, b, radius);
                if (hitL && hitR) { stack[sp++] = left + 1; current = left; continue; }
                if (hitL) { current = left; continue; }
                if (hitR) { current = left + 1; continue; }
            }
            if (sp == 0) return true;
            current = stack[--sp];
        }
    }

    /// <summary>
    /// <see cref="QueryCapsule{TVisitor}"/> into a buffer: returns the total number of candidates; when it exceeds
    /// <c>output.Length</c>, only the first <c>output.Length</c> (in visiting order) were written.
    /// </summary>
    public unsafe int CollectCapsule(Double3 a, Double3 b, double radius, Span<int> output)
    {
        fixed (int* ptr = output)
        {
            var sink = new CollectVisitor(ptr, output.Length);
            QueryCapsule(a, b, radius, ref sink);
            return sink.Count;
        }
    }

    /// <summary>The exact float box of the triangle in leaf slot <paramref name="slot"/>.</summary>
    private Aabb3 SlotBox(int slot)
    {
        // Coordinate k of the slot is 4·k floats after its first (the group's lane stride).
        ReadOnlySpan<float> c = _corners.AsSpan(WatertightBatch.IndexOf(slot, 0), 33);
        return new Aabb3(
            new Double3(MathF.Min(c[0], MathF.Min(c[12], c[24])), MathF.Min(c[4], MathF.Min(c[16], c[28])), MathF.Min(c[8], MathF.Min(c[20], c[32]))),
            new Double3(MathF.Max(c[0], MathF.Max(c[12], c[24])), MathF.Max(c[4], MathF.Max(c[16], c[28])), MathF.Max(c[8], MathF.Max(c[20], c[32]))));
    }
}
