namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>Why a triangle of a <see cref="TriangleMesh"/> is or is not placed in a <see cref="TriangleBvh"/>.</summary>
public enum TriangleStatus
{
    /// <summary>Indices in range, finite vertices, non-zero computed normal: intersectable.</summary>
    Valid,
    /// <summary>At least one index is negative or ≥ the vertex count.</summary>
    IndexOutOfRange,
    /// <summary>At least one vertex has a NaN or infinite coordinate.</summary>
    NonFiniteVertex,
    /// <summary>The cross product of two edges (in double, from the float vertices) is exactly zero: no area, never hit.</summary>
    Degenerate,
}
