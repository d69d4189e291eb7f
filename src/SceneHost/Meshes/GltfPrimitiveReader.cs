using System;
using System.Collections.Generic;
using System.Numerics;
using SharpGLTF.Schema2;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>One glTF mesh primitive → one <see cref="ImportedMesh"/>, with element-level checks of indices and values.</summary>
internal static class GltfPrimitiveReader
{
    /// <summary>The mesh, or null when the primitive is skipped (non-triangle mode, or nothing left) and counted.</summary>
    public static ImportedMesh? Read(Mesh mesh, MeshPrimitive primitive, string path, ImportStats stats)
    {
        string where = $"mesh {mesh.LogicalIndex}{(string.IsNullOrEmpty(mesh.Name) ? "" : $" '{mesh.Name}'")} primitive {primitive.LogicalIndex}";
        PrimitiveType mode = primitive.DrawPrimitiveType;
        if (mode is not (PrimitiveType.TRIANGLES or PrimitiveType.TRIANGLE_STRIP or PrimitiveType.TRIANGLE_FAN))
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

        List<int> raw = Indices(primitive, vertexCount, where, path);
        List<int> triangles = Triangulate(raw, mode);
        string name = mesh.Primitives.Count == 1 ? MeshName(mesh) : $"{MeshName(mesh)}/{primitive.LogicalIndex}";
        return MeshAssembler.Assemble(name, positions, triangles, normals, uvs, primitive.Material?.LogicalIndex ?? -1, stats);
    }

    private static string MeshName(Mesh mesh) => string.IsNullOrEmpty(mesh.Name) ? $"mesh{mesh.LogicalIndex}" : mesh.Name;

    private static float[] Vectors3(Accessor a, string semantic, string where, string path)
    {
        IList<Vector3> values = Guard(() => a.AsVector3Array(), a, semantic, where, path);
        float[] result = new float[3 * values.Count];
        for (int i = 0; i < values.Count; i++)
        {
            Vector3 v = values[i];
            if (!float.IsFinite(v.X) || !float.IsFinite(v.Y) || !float.IsFinite(v.Z))
                throw new MeshImportException(path, null,
                    $"accessor {a.LogicalIndex} ({semantic} of {where}) has {NonFinite(v.X, v.Y, v.Z)} at element {i}");
            result[3 * i] = v.X; result[3 * i + 1] = v.Y; result[3 * i + 2] = v.Z;
        }
        return result;
    }

    private static float[] Vectors2(Accessor a, string where, string path)
    {
        IList<Vector2> values = Guard(() => a.AsVector2Array(), a, "TEXCOORD_0", where, path);
        float[] result = new float[2 * values.Count];
        for (int i = 0; i < values.Count; i++)
        {
            Vector2 v = values[i];
            if (!float.IsFinite(v.X) || !float.IsFinite(v.Y))
                throw new MeshImportException(path, null,
                    $"accessor {a.LogicalIndex} (TEXCOORD_0 of {where}) has {NonFinite(v.X, v.Y, 0)} at element {i}");
            result[2 * i] = v.X; result[2 * i + 1] = v.Y;
        }
        return result;
    }

    private static string NonFinite(float x, float y, float z) => float.IsNaN(x) || float.IsNaN(y) || float.IsNaN(z) ? "NaN" : "an infinite value";

    private static void CheckCount(float[]? values, int dims, int vertexCount, string semantic, string where, string path)
    {
        if (values is not null && values.Length != dims * vertexCount)
            throw new MeshImportException(path, null,
                $"{where}: {semantic} has {values.Length / dims} elements but POSITION has {vertexCount}");
    }

    private static List<int> Indices(MeshPrimitive primitive, int vertexCount, string where, string path)
    {
        var result = new List<int>();
        if (primitive.IndexAccessor is not { } a)
        {
            for (int i = 0; i < vertexCount; i++) result.Add(i);
            return result;
        }
        IList<uint> values = Guard(() => a.AsIndicesArray(), a, "indices", where, path);
        for (int i = 0; i < values.Count; i++)
        {
            uint v = values[i];
            if (v >= (uint)vertexCount)
                throw new MeshImportException(path, null,
                    $"accessor {a.LogicalIndex} (indices of {where}) has index {v} at element {i}, out of range ({vertexCount} vertices)");
            result.Add((int)v);
        }
        return result;
    }

    /// <summary>Triangle list from triangles, strip or fan order (glTF 2.0 §3.7.2.1), keeping the front face counter-clockwise.</summary>
    private static List<int> Triangulate(List<int> v, PrimitiveType mode)
    {
        if (mode == PrimitiveType.TRIANGLES)
        {
            if (v.Count % 3 != 0) v.RemoveRange(v.Count - v.Count % 3, v.Count % 3);
            return v;
        }
        var t = new List<int>(3 * Math.Max(0, v.Count - 2));
        for (int i = 0; i + 2 < v.Count; i++)
        {
            if (mode == PrimitiveType.TRIANGLE_FAN) { t.Add(v[0]); t.Add(v[i + 1]); t.Add(v[i + 2]); }
            else if (i % 2 == 0) { t.Add(v[i]); t.Add(v[i + 1]); t.Add(v[i + 2]); }
            else { t.Add(v[i + 1]); t.Add(v[i]); t.Add(v[i + 2]); }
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
