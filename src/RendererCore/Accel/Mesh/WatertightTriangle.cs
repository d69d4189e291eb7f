using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>The watertight segment/triangle test used by <see cref="TriangleBvh"/>, for single triangles (oracles, tools).</summary>
public static class WatertightTriangle
{
    /// <summary>
    /// Intersects the segment a→b (t ∈ [0, <paramref name="tMax"/>]) with the float triangle v0, v1, v2, both
    /// faces, exactly as the BVH does. Returns t and the barycentric weights u (of v1) and v (of v2).
    /// </summary>
    public static bool Intersect(Double3 a, Double3 b, float v0x, float v0y, float v0z, float v1x, float v1y, float v1z,
        float v2x, float v2y, float v2z, double tMax, out double t, out double u, out double v)
    {
        var seg = new WatertightSegment(a, b);
        var p = new Corners { X0 = v0x, Y0 = v0y, Z0 = v0z, X1 = v1x, Y1 = v1y, Z1 = v1z, X2 = v2x, Y2 = v2y, Z2 = v2z };
        return seg.Intersect(ref p.X0, 1, tMax, out t, out u, out v);
    }

    /// <summary>Triangle <paramref name="triangle"/> of <paramref name="mesh"/>; false for invalid triangles.</summary>
    public static bool Intersect(Double3 a, Double3 b, TriangleMesh mesh, int triangle, double tMax,
        out double t, out double u, out double v)
    {
        t = u = v = 0;
        if (mesh.Classify(triangle) != TriangleStatus.Valid) return false;
        var pos = mesh.Positions;
        var idx = mesh.Indices;
        int i0 = 3 * idx[3 * triangle], i1 = 3 * idx[3 * triangle + 1], i2 = 3 * idx[3 * triangle + 2];
        return Intersect(a, b, pos[i0], pos[i0 + 1], pos[i0 + 2], pos[i1], pos[i1 + 1], pos[i1 + 2],
            pos[i2], pos[i2 + 1], pos[i2 + 2], tMax, out t, out u, out v);
    }

    private struct Corners
    {
        public float X0, Y0, Z0, X1, Y1, Z1, X2, Y2, Z2;
    }
}
