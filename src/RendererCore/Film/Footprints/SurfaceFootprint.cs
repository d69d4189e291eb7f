using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// What one film sample covers on the surface its ray hit first, from its ray bundle (<see cref="RayBundle"/>): the
/// change of the hit point per film pixel along x and y (on the hit's tangent plane), and on a mesh with UVs the same
/// change of UV. The default value is no footprint (lookups at the hit point only).
/// </summary>
public readonly struct SurfaceFootprint
{
    /// <summary>∂(hit point)/∂(film x) and ∂/∂(film y), world units per pixel.</summary>
    public readonly Double3 DpDx, DpDy;
    /// <summary>∂(u, v)/∂(film x) and ∂/∂(film y) (meshes with UVs; zero elsewhere).</summary>
    public readonly double DuDx, DvDx, DuDy, DvDy;
    /// <summary>Side, in pixels, of the film box one sample stands for (1 at one sample per pixel, ½ above); 0: no footprint.</summary>
    public readonly double Scale;
    public readonly bool HasUv;

    public SurfaceFootprint(Double3 dpDx, Double3 dpDy, double scale)
    {
        DpDx = dpDx; DpDy = dpDy; Scale = scale;
        DuDx = DvDx = DuDy = DvDy = 0; HasUv = false;
    }

    private SurfaceFootprint(in SurfaceFootprint f, double duDx, double dvDx, double duDy, double dvDy)
    {
        this = f;
        DuDx = duDx; DvDx = dvDx; DuDy = duDy; DvDy = dvDy; HasUv = true;
    }

    public bool IsValid => Scale > 0;

    /// <summary>
    /// Whether the material at hit <paramref name="h"/> reads a lookup a footprint filters (a texture on a mesh with
    /// UVs, or a checker) at its own surface: mirrors and dielectrics do not (what they show comes through spawned rays).
    /// </summary>
    public static bool IsUsedAt(Snapshot.SceneSnapshot snapshot, in Geometry.GeometryHit h, out bool textured)
    {
        int material = snapshot.Instances.MaterialIndex[h.InstanceIndex];
        Snapshot.MaterialTable m = snapshot.Materials;
        textured = false;
        if (m.Kind.Length > material && m.Kind[material] is Scene.MaterialKind.Mirror or Scene.MaterialKind.Dielectric) return false;
        textured = h.PrimitiveId >= 0 && ((m.BaseColorTexture.Length > material && m.BaseColorTexture[material] is not null)
            || (m.EmissiveTexture.Length > material && m.EmissiveTexture[material] is not null));
        return textured || m.HasChecker[material];
    }

    /// <summary>
    /// This footprint with its UV change on triangle <paramref name="triangle"/> of <paramref name="mesh"/>: the point
    /// changes are taken into the mesh's frame and written in the triangle's edge vectors, whose UV changes are known
    /// (the triangle's own linear UV map, continued past its edges as a ray differential is).
    /// </summary>
    public SurfaceFootprint WithMeshUv(TriangleMesh mesh, in Affine3 localFromWorld, int triangle)
    {
        if (!IsValid || !mesh.HasUvs) return this;
        var idx = mesh.Indices; var p = mesh.Positions; var uv = mesh.Uvs;
        int i0 = idx[3 * triangle], i1 = idx[3 * triangle + 1], i2 = idx[3 * triangle + 2];
        Double3 p0 = new(p[3 * i0], p[3 * i0 + 1], p[3 * i0 + 2]);
        Double3 e1 = new Double3(p[3 * i1], p[3 * i1 + 1], p[3 * i1 + 2]) - p0, e2 = new Double3(p[3 * i2], p[3 * i2 + 1], p[3 * i2 + 2]) - p0;
        double a = Double3.Dot(e1, e1), b = Double3.Dot(e1, e2), c = Double3.Dot(e2, e2), det = a * c - b * b;
        if (!(det > 1e-300)) return this;
        double du1 = uv[2 * i1] - uv[2 * i0], dv1 = uv[2 * i1 + 1] - uv[2 * i0 + 1], du2 = uv[2 * i2] - uv[2 * i0], dv2 = uv[2 * i2 + 1] - uv[2 * i0 + 1];
        (double ax, double bx) = Solve(localFromWorld.TransformVector(DpDx));
        (double ay, double by) = Solve(localFromWorld.TransformVector(DpDy));
        return new SurfaceFootprint(in this, ax * du1 + bx * du2, ax * dv1 + bx * dv2, ay * du1 + by * du2, ay * dv1 + by * dv2);

        (double, double) Solve(Double3 d)
        {
            double r1 = Double3.Dot(d, e1), r2 = Double3.Dot(d, e2);
            return ((c * r1 - b * r2) / det, (a * r2 - b * r1) / det);
        }
    }
}
