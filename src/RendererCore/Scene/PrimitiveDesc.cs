using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>Kind of analytic primitive; each is defined in its local frame.</summary>
public enum PrimitiveKind : byte
{
    /// <summary>Unit-radius sphere at the local origin (size via transform scale).</summary>
    Sphere = 0,
    /// <summary>Box with half-extents (0.5, 0.5, 0.5) at the local origin (unit cube).</summary>
    Box = 1,
    /// <summary>Infinite plane y = 0, normal +y.</summary>
    Plane = 2,
    /// <summary>Annulus in the plane y = 0 with inner radius <see cref="PrimitiveDesc.InnerRadius"/> and outer radius 1.</summary>
    Disk = 3,
    /// <summary>
    /// A triangle mesh instance (<see cref="MeshInstanceDesc"/>); never authored as a <see cref="PrimitiveDesc"/>,
    /// it marks mesh instances in the snapshot's instance arrays.
    /// </summary>
    Mesh = 4,
}

/// <summary>An analytic primitive placed in the world by a local-to-world transform.</summary>
public sealed record PrimitiveDesc
{
    public string Path { get; init; } = "";
    public PrimitiveKind Kind { get; init; }
    public Affine3 WorldFromLocal { get; init; } = Affine3.Identity;
    /// <summary>Disk only: inner radius relative to the outer radius (0 = full disk).</summary>
    public double InnerRadius { get; init; }
    /// <summary>Index into <see cref="SceneDescription.Materials"/>.</summary>
    public int MaterialIndex { get; init; }
}
