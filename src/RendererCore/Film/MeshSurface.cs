using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry.Primitives;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Shading attributes at a point of a mesh triangle: the interpolated normal facing the ray, and the UV.</summary>
public readonly struct MeshSurface
{
    /// <summary>Unit world shading normal on the same side as the facing geometric normal.</summary>
    public readonly Double3 Normal;
    public readonly bool HasUv;
    public readonly double U, V;

    private MeshSurface(Double3 normal, bool hasUv, double u, double v) { Normal = normal; HasUv = hasUv; U = u; V = v; }

    public (double U, double V) Uv => (U, V);

    /// <summary>
    /// Barycentric interpolation (weights 1 − b1 − b2, b1, b2) of the vertex normals — mapped to world space by the
    /// inverse transpose — and UVs of <paramref name="triangle"/>. Without normals (or where they cancel) the
    /// facing geometric normal is used; an interpolated normal pointing away from the ray is flipped towards it.
    /// </summary>
    public static MeshSurface At(TriangleMesh mesh, in Affine3 localFromWorld, int triangle, double b1, double b2, Double3 facingGeometric)
    {
        // Nothing to interpolate: the facing geometric normal, without reading the triangle's corners.
        if (!mesh.HasNormals && !mesh.HasUvs) return new MeshSurface(facingGeometric, false, 0, 0);
        var idx = mesh.Indices;
        int i0 = idx[3 * triangle], i1 = idx[3 * triangle + 1], i2 = idx[3 * triangle + 2];
        double b0 = 1 - b1 - b2;
        Double3 normal = facingGeometric;
        if (mesh.HasNormals)
        {
            var n = mesh.Normals;
            Double3 local = new Double3(n[3 * i0], n[3 * i0 + 1], n[3 * i0 + 2]) * b0
                + new Double3(n[3 * i1], n[3 * i1 + 1], n[3 * i1 + 2]) * b1
                + new Double3(n[3 * i2], n[3 * i2 + 1], n[3 * i2 + 2]) * b2;
            Double3 world = localFromWorld.TransposeTransformVector(local);
            double len = world.Length();
            if (len > 1e-30 && double.IsFinite(len))
            {
                world /= len;
                normal = Double3.Dot(world, facingGeometric) < 0 ? -world : world;
            }
        }
        if (!mesh.HasUvs) return new MeshSurface(normal, false, 0, 0);
        var uv = mesh.Uvs;
        double u = b0 * uv[2 * i0] + b1 * uv[2 * i1] + b2 * uv[2 * i2];
        double v = b0 * uv[2 * i0 + 1] + b1 * uv[2 * i1 + 1] + b2 * uv[2 * i2 + 1];
        return new MeshSurface(normal, true, u, v);
    }
}
