using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>Geometry entities for broadphase: world AABBs and the instance each one stands for (charter §5.1).</summary>
public sealed class GeometryEntitySOA
{
    public int Count => Paths.Length;
    public string[] Paths { get; init; } = [];
    public Aabb3[] WorldBounds { get; init; } = [];
    /// <summary>Index into <see cref="InstanceSOA"/>.</summary>
    public int[] InstanceIndex { get; init; } = [];

    public static GeometryEntitySOA Empty() => new();
}
