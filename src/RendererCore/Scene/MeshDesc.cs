using XPrimeRay.RendererCore.Accel.Mesh;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// One triangle mesh in its own space with its per-vertex data (normals, UVs: see <see cref="TriangleMesh"/>).
/// The snapshot builds one BLAS per mesh, shared by every <see cref="MeshInstanceDesc"/> that places it.
/// </summary>
public sealed record MeshDesc
{
    /// <summary>For messages and stats (e.g. the source file and mesh name).</summary>
    public string Name { get; init; } = "mesh";
    public required TriangleMesh Mesh { get; init; }
}
