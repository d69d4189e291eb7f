using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// Last step shared by both importers, after they have checked index ranges and finiteness with their own
/// messages: drops degenerate triangles and empty meshes, counting both.
/// </summary>
internal static class MeshAssembler
{
    /// <summary>The mesh, or null (counted) when no triangle is left.</summary>
    public static ImportedMesh? Assemble(string name, float[] positions, List<int> indices, float[]? normals, float[]? uvs,
        int materialIndex, ImportStats stats)
    {
        var kept = new List<int>(indices.Count);
        for (int t = 0; t + 2 < indices.Count; t += 3)
        {
            int a = indices[t], b = indices[t + 1], c = indices[t + 2];
            if (IsDegenerate(positions, a, b, c)) { stats.DegenerateTrianglesSkipped++; continue; }
            kept.Add(a); kept.Add(b); kept.Add(c);
        }
        if (kept.Count == 0) { stats.EmptyMeshesSkipped++; return null; }
        var mesh = new ImportedMesh(name, positions, kept.ToArray(), normals, uvs, materialIndex);
        stats.Meshes++;
        stats.Triangles += mesh.TriangleCount;
        stats.Vertices += mesh.VertexCount;
        return mesh;
    }

    /// <summary>
    /// <see cref="Assemble(string, float[], List{int}, float[], float[], int, ImportStats)"/> over an index array the
    /// caller hands over: degenerate triangles are dropped by compacting it in place, so a large mesh is not copied.
    /// </summary>
    public static ImportedMesh? Assemble(string name, float[] positions, int[] indices, float[]? normals, float[]? uvs,
        int materialIndex, ImportStats stats)
    {
        int kept = 0;
        for (int t = 0; t + 2 < indices.Length; t += 3)
        {
            int a = indices[t], b = indices[t + 1], c = indices[t + 2];
            if (IsDegenerate(positions, a, b, c)) { stats.DegenerateTrianglesSkipped++; continue; }
            indices[kept] = a; indices[kept + 1] = b; indices[kept + 2] = c;
            kept += 3;
        }
        if (kept == 0) { stats.EmptyMeshesSkipped++; return null; }
        var mesh = new ImportedMesh(name, positions, kept == indices.Length ? indices : indices[..kept], normals, uvs, materialIndex);
        stats.Meshes++;
        stats.Triangles += mesh.TriangleCount;
        stats.Vertices += mesh.VertexCount;
        return mesh;
    }

    // The same test as RendererCore's TriangleMesh.Classify: the exact double cross product of float corners is zero.
    private static bool IsDegenerate(float[] p, int a, int b, int c)
    {
        var v0 = new Double3(p[3 * a], p[3 * a + 1], p[3 * a + 2]);
        var v1 = new Double3(p[3 * b], p[3 * b + 1], p[3 * b + 2]);
        var v2 = new Double3(p[3 * c], p[3 * c + 1], p[3 * c + 2]);
        return Double3.Cross(v1 - v0, v2 - v0) == Double3.Zero;
    }
}
