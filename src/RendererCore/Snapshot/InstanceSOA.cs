using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Tiers;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>
/// Placed shapes as struct-of-arrays: what each instance is, where, and with which material. Analytic
/// primitives and mesh instances share these arrays in ordinal path order; a mesh instance has
/// <see cref="PrimitiveKind.Mesh"/> and the index of its BLAS in <see cref="SceneSnapshot.Meshes"/>.
/// </summary>
public sealed class InstanceSOA
{
    public int Count => Kind.Length;
    public PrimitiveKind[] Kind { get; init; } = [];
    /// <summary>Mesh (BLAS) id, or −1 for analytic primitives.</summary>
    public int[] MeshId { get; init; } = [];
    public int[] MaterialIndex { get; init; } = [];
    public Affine3[] WorldFromLocal { get; init; } = [];
    public Affine3[] LocalFromWorld { get; init; } = [];
    /// <summary>Shape parameter (disk: inner radius over outer radius).</summary>
    public double[] ShapeParam { get; init; } = [];

    public static InstanceSOA Empty() => new();
}
