namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Counts of the triangles of a <see cref="TriangleMesh"/> that cannot be intersected, by reason, with the
/// first offending triangle of each kind (−1 when none) so an importer can name the element in its message.
/// Bad triangles are skipped by the BVH, never fatal.
/// </summary>
public sealed record MeshValidationReport(
    int TriangleCount,
    int ValidCount,
    int IndexOutOfRangeCount,
    int NonFiniteVertexCount,
    int DegenerateCount,
    int NonFiniteVertexIndexCount,
    int FirstIndexOutOfRange,
    int FirstNonFiniteVertex,
    int FirstDegenerate)
{
    /// <summary>Triangles skipped for any reason.</summary>
    public int SkippedCount => TriangleCount - ValidCount;

    /// <summary>Whether every triangle is intersectable.</summary>
    public bool IsClean => SkippedCount == 0;
}
