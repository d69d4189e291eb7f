namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>Threading knobs of <see cref="TriangleBvh.Build"/>; they change the build time, never the tree.</summary>
public sealed class TriangleBvhBuildOptions
{
    /// <summary>Default options: all cores, subtrees of at least 8192 triangles built in parallel.</summary>
    public static TriangleBvhBuildOptions Default { get; } = new();

    /// <summary>Most threads used (−1: no limit; 1: a fully sequential build).</summary>
    public int MaxDegreeOfParallelism { get; init; } = -1;

    /// <summary>Nodes with at least this many triangles build their two subtrees as parallel tasks.</summary>
    public int ParallelThreshold { get; init; } = 8192;
}
