using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// One imported triangle mesh with a single material, in its own space. Arrays are laid out as
/// RendererCore's <c>TriangleMesh</c> takes them (x, y, z per vertex; three indices per triangle; empty
/// normals/UVs when the file had none), so building the BLAS mesh is
/// <c>new TriangleMesh(m.Positions.Span, m.Indices.Span, m.Normals.Span, m.Uvs.Span)</c>.
/// </summary>
/// <remarks>
/// The importers guarantee: every index is in range, every position and normal is finite, and no triangle
/// is degenerate (those are skipped and counted in <see cref="ImportStats"/>). Normals are the file's, not
/// generated: when absent, shading uses the face normal.
/// </remarks>
public sealed class ImportedMesh
{
    /// <exception cref="ArgumentException">Array lengths do not describe whole vertices and triangles.</exception>
    public ImportedMesh(string name, float[] positions, int[] indices, float[]? normals, float[]? uvs, int materialIndex)
    {
        ArgumentNullException.ThrowIfNull(positions);
        ArgumentNullException.ThrowIfNull(indices);
        if (positions.Length % 3 != 0) throw new ArgumentException("positions must hold x, y, z per vertex", nameof(positions));
        if (indices.Length % 3 != 0) throw new ArgumentException("indices must hold three per triangle", nameof(indices));
        int vertices = positions.Length / 3;
        if (normals is { Length: > 0 } && normals.Length != 3 * vertices)
            throw new ArgumentException($"normals must be empty or hold 3 × {vertices} values", nameof(normals));
        if (uvs is { Length: > 0 } && uvs.Length != 2 * vertices)
            throw new ArgumentException($"uvs must be empty or hold 2 × {vertices} values", nameof(uvs));
        Name = name;
        Positions = positions;
        Indices = indices;
        Normals = normals ?? [];
        Uvs = uvs ?? [];
        MaterialIndex = materialIndex;
    }

    public string Name { get; }
    /// <summary>x, y, z per vertex.</summary>
    public ReadOnlyMemory<float> Positions { get; }
    /// <summary>Three vertex indices per triangle, counter-clockwise seen from the front (glTF and OBJ agree).</summary>
    public ReadOnlyMemory<int> Indices { get; }
    /// <summary>x, y, z per vertex as written in the file (not renormalised), or empty.</summary>
    public ReadOnlyMemory<float> Normals { get; }
    /// <summary>u, v per vertex, or empty. glTF convention: v = 0 is the image's top row (OBJ's v is flipped on import).</summary>
    public ReadOnlyMemory<float> Uvs { get; }
    /// <summary>Index into <see cref="ImportedScene.Materials"/>; −1 for none (the scene's default material).</summary>
    public int MaterialIndex { get; }

    public int VertexCount => Positions.Length / 3;
    public int TriangleCount => Indices.Length / 3;
    public bool HasNormals => !Normals.IsEmpty;
    public bool HasUvs => !Uvs.IsEmpty;

    /// <summary>Vertex <paramref name="vertex"/> as an exact double vector.</summary>
    public Double3 GetPosition(int vertex)
    {
        ReadOnlySpan<float> p = Positions.Span;
        return new Double3(p[3 * vertex], p[3 * vertex + 1], p[3 * vertex + 2]);
    }

    /// <summary>The three corners of <paramref name="triangle"/>.</summary>
    public (Double3 V0, Double3 V1, Double3 V2) GetTriangle(int triangle)
    {
        ReadOnlySpan<int> i = Indices.Span;
        return (GetPosition(i[3 * triangle]), GetPosition(i[3 * triangle + 1]), GetPosition(i[3 * triangle + 2]));
    }
}
