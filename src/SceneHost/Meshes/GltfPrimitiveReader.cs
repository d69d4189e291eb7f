using System;
using System.Collections.Generic;
using System.Numerics;
using SharpGLTF.Schema2;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// One glTF mesh primitive → one <see cref="ImportedMesh"/> through SharpGLTF, with element-level checks of indices and
/// values. The checks, their messages and the assembly are shared with <see cref="GltfFastReader"/>, so both readers
/// accept, name and build the same things.
/// </summary>
internal static class GltfPrimitiveReader
{
    /// <summary>The mesh, or null when the primitive is skipped (non-triangle mode, or nothing left) and counted.</summary>
    public static ImportedMesh? Read(Mesh mesh, MeshPrimitive primitive, string path, ImportStats stats)
    {
        string where = Where(mesh.LogicalIndex, mesh.Name, primitive.LogicalIndex);
        int mode = (int)primitive.DrawPrimitiveType;
        if (!IsTriangles(mode))
        {
            stats.NonTrianglePrimitivesSkipped++;
            return null;
        }
        Accessor positionAccessor = primitive.GetVertexAccessor("POSITION")
            ?? throw new MeshImportException(path, null, $"{where} has no POSITION attribute");
        float[] positions = Vectors3(positionAccessor, "POSITION", where, path);
        int vertexCount = positions.Length / 3;
        float[]? normals = primitive.GetVertexAccessor("NORMAL") is { } n ? Vectors3(n, "NORMAL", where, path) : null;
        float[]? uvs = primitive.GetVertexAccessor("TEXCOORD_0") is { } t ? Vectors2(t, where, path) : null;
        CheckCount(normals, 3, vertexCount, "NORMAL", where, path);
        CheckCount(uvs, 2, vertexCount, "TEXCOORD_0", where, path);

        int[] raw = Indices(primitive, vertexCount, where, path);
        return Assemble(MeshName(mesh.LogicalIndex, mesh.Name), mesh.Primitives.Count, primitive.LogicalIndex, mode,
            positions, raw, normals, uvs, primitive.Material?.LogicalIndex ?? -1, stats);
    }

    /// <summary>How messages name a primitive: <c>mesh 0 'name' primitive 1</c>.</summary>
    internal static string Where(int meshIndex, string? meshName, int primitiveIndex) =>
        $"mesh {meshIndex}{(string.IsNullOrEmpty(meshName) ? "" : $" '{meshName}'")} primitive {primitiveIndex}";

    internal static string MeshName(int meshIndex, string? meshName) => string.IsNullOrEmpty(meshName) ? $"mesh{meshIndex}" : meshName;

    /// <summary>Triangles, strip or fan (glTF modes 4–6); points and lines (0–3) are skipped.</summary>
    internal static bool IsTriangles(int mode) => mode is 4 or 5 or 6;

    /// <summary>
    /// Triangulates the raw indices (which this call may reorder in place) and assembles the mesh, named by its glTF
    /// mesh and, when the mesh has several primitives, the primitive.
    /// </summary>
    internal static ImportedMesh? Assemble(string meshName, int primitiveCount, int primitiveIndex, int mode, float[] positions,
        int[] raw, float[]? normals, float[]? uvs, int materialIndex, ImportStats stats)
    {
        int[] triangles = Triangulate(raw, mode);
        string name = primitiveCount == 1 ? meshName : $"{meshName}/{primitiveIndex}";
        return MeshAssembler.Assemble(name, positions, triangles, normals, uvs, materialIndex, stats);
    }

    private static float[] Vectors3(Accessor a, string semantic, string where, string path)
    {
        IList<Vector3> values = Guard(() => a.AsVector3Array(), a, semantic, where, path);
        float[] result = new float[3 * values.Count];
        for (int i = 0; i < values.Count; i++)
        {
            Vector3 v = values[i];
            result[3 * i] = v.X; result[3 * i + 1] = v.Y; result[3 * i + 2] = v.Z;
        }
        CheckFinite(result, 3, a.LogicalIndex, semantic, where, path);
        return result;
    }

    private static float[] Vectors2(Accessor a, string where, string path)
    {
        IList<Vector2> values = Guard(() => a.AsVector2Array(), a, "TEXCOORD_0", where, path);
        float[] result = new float[2 * values.Count];
        for (int i = 0; i < values.Count; i++)
        {
            Vector2 v = values[i];
            result[2 * i] = v.X; result[2 * i + 1] = v.Y;
        }
        CheckFinite(result, 2, a.LogicalIndex, "TEXCOORD_0", where, path);
        return result;
    }

    /// <summary>Throws, naming the first element with a NaN or infinite component, unless every value is finite.</summary>
    internal static void CheckFinite(float[] values, int dims, int accessor, string semantic, string where, string path)
    {
        for (int i = 0; i < values.Length; i++)
        {
            if (float.IsFinite(values[i])) continue;
            int element = i / dims;
            bool nan = false;
            for (int k = 0; k < dims; k++) nan |= float.IsNaN(values[dims * element + k]);
            throw new MeshImportException(path, null,
                $"accessor {accessor} ({semantic} of {where}) has {(nan ? "NaN" : "an infinite value")} at element {element}");
        }
    }

    internal static void CheckCount(float[]? values, int dims, int vertexCount, string semantic, string where, string path)
    {
        if (values is not null && values.Length != dims * vertexCount)
            throw new MeshImportException(path, null,
                $"{where}: {semantic} has {values.Length / dims} elements but POSITION has {vertexCount}");
    }

    /// <summary>Throws, naming the first index out of range, unless every index names a vertex.</summary>
    internal static void CheckIndices(ReadOnlySpan<int> indices, int vertexCount, int accessor, string where, string path)
    {
        for (int i = 0; i < indices.Length; i++)
        {
            uint v = (uint)indices[i];
            if (v >= (uint)vertexCount)
                throw new MeshImportException(path, null,
                    $"accessor {accessor} (indices of {where}) has index {v} at element {i}, out of range ({vertexCount} vertices)");
        }
    }

    /// <summary>0, 1, …, n − 1: the vertices in order, for a primitive without indices.</summary>
    internal static int[] Sequence(int vertexCount)
    {
        int[] result = new int[vertexCount];
        for (int i = 0; i < vertexCount; i++) result[i] = i;
        return result;
    }

    private static int[] Indices(MeshPrimitive primitive, int vertexCount, string where, string path)
    {
        if (primitive.IndexAccessor is not { } a) return Sequence(vertexCount);
        IList<uint> values = Guard(() => a.AsIndicesArray(), a, "indices", where, path);
        int[] result = new int[values.Count];
        for (int i = 0; i < values.Count; i++) result[i] = (int)values[i]; // bits kept: CheckIndices reads them unsigned
        CheckIndices(result, vertexCount, a.LogicalIndex, where, path);
        return result;
    }

    /// <summary>Triangle list from triangles, strip or fan order (glTF 2.0 §3.7.2.1), keeping the front face counter-clockwise.</summary>
    private static int[] Triangulate(int[] v, int mode)
    {
        if (mode == 4) return v.Length % 3 == 0 ? v : v[..(v.Length - v.Length % 3)];
        int[] t = new int[3 * Math.Max(0, v.Length - 2)];
        for (int i = 0; i + 2 < v.Length; i++)
        {
            if (mode == 6) { t[3 * i] = v[0]; t[3 * i + 1] = v[i + 1]; t[3 * i + 2] = v[i + 2]; }
            else if (i % 2 == 0) { t[3 * i] = v[i]; t[3 * i + 1] = v[i + 1]; t[3 * i + 2] = v[i + 2]; }
            else { t[3 * i] = v[i + 1]; t[3 * i + 1] = v[i]; t[3 * i + 2] = v[i + 2]; }
        }
        return t;
    }

    /// <summary>SharpGLTF reads lazily: an accessor that overruns its buffer view fails here, named by us.</summary>
    private static T Guard<T>(Func<T> read, Accessor a, string semantic, string where, string path)
    {
        try { return read(); }
        catch (Exception e) when (e is ArgumentException or InvalidOperationException or IndexOutOfRangeException or NotSupportedException)
        {
            throw new MeshImportException(path, null, $"accessor {a.LogicalIndex} ({semantic} of {where}) cannot be read: {e.Message}", e);
        }
    }
}
