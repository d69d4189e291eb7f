using System;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// One surface of an ArrayMesh as plain arrays, in Godot's own conventions: what the live reader gets from
/// <c>Mesh.SurfaceGetArrays</c> and what the .tscn reader decodes from a saved <c>_surfaces</c> entry. An ArrayMesh
/// <see cref="GodotResource"/> holds a list of these under <see cref="PropertyKey"/>.
/// </summary>
/// <param name="Primitive">Mesh.PrimitiveType; only <see cref="Triangles"/> (3) is rendered.</param>
/// <param name="Positions">x, y, z per vertex.</param>
/// <param name="Indices">Three per triangle, clockwise seen from the front (Godot's winding); empty: vertices taken in order.</param>
/// <param name="Normals">x, y, z per vertex, or empty.</param>
/// <param name="Uvs">u, v per vertex (v = 0 is the image's top row), or empty.</param>
/// <param name="Material">The surface's own material, or null.</param>
public sealed record GodotMeshSurface(int Primitive, float[] Positions, int[] Indices, float[] Normals, float[] Uvs, GodotResource? Material)
{
    /// <summary>The ArrayMesh property that carries the surfaces (Godot's own storage name).</summary>
    public const string PropertyKey = "_surfaces";

    /// <summary>Mesh.PrimitiveType.PRIMITIVE_TRIANGLES.</summary>
    public const int Triangles = 3;

    public int VertexCount => Positions.Length / 3;

    /// <summary>
    /// The triangle indices in counter-clockwise front-face order (what the renderer's meshes use): Godot's
    /// clockwise triangles with corners 1 and 2 swapped; a non-indexed surface numbers its vertices in order.
    /// </summary>
    public int[] CounterClockwiseIndices()
    {
        int[] src = Indices.Length > 0 ? Indices : Sequence(VertexCount - VertexCount % 3);
        int[] r = new int[src.Length - src.Length % 3];
        for (int t = 0; t + 2 < src.Length; t += 3) { r[t] = src[t]; r[t + 1] = src[t + 2]; r[t + 2] = src[t + 1]; }
        return r;
    }

    private static int[] Sequence(int n)
    {
        int[] s = new int[Math.Max(n, 0)];
        for (int i = 0; i < s.Length; i++) s[i] = i;
        return s;
    }
}
