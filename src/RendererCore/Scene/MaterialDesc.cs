using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>Surface material: its kind, Lambert base colour, emission, optional checker pattern (linear RGB), index of a dielectric.</summary>
public sealed record MaterialDesc
{
    /// <summary>Index of refraction of a <see cref="MaterialKind.Dielectric"/> interior (crown glass by default).</summary>
    public const double DefaultIor = 1.5;

    public string Name { get; init; } = "default";
    public MaterialKind Kind { get; init; } = MaterialKind.Diffuse;
    /// <summary>Index of refraction inside a dielectric (the outside is vacuum, n = 1); used by dielectrics only.</summary>
    public double Ior { get; init; } = DefaultIor;
    /// <summary>
    /// Path of a field bound to a dielectric's interior ("fields/&lt;name&gt;"), or null for homogeneous glass of index
    /// <see cref="Ior"/>. The field then acts only inside the object: its n there sets the Snell jump at the surface,
    /// and rays inside curve through it (docs/GEOMETRY.md "Dielectrics with a field inside").
    /// </summary>
    public string? InteriorField { get; init; }
    public Double3 BaseColor { get; init; } = new(0.8, 0.8, 0.8);
    public Double3 Emission { get; init; }
    /// <summary>Second colour of the checker; null means no checker.</summary>
    public Double3? CheckerColor { get; init; }
    /// <summary>Checker cell size in world units (3-D checker over the hit point).</summary>
    public double CheckerScale { get; init; } = 1;
    /// <summary>Multiplies <see cref="BaseColor"/> at the hit's UV on meshes with UVs; ignored elsewhere.</summary>
    public TextureDesc? BaseColorTexture { get; init; }
    /// <summary>Multiplies <see cref="Emission"/> at the hit's UV on meshes with UVs; ignored elsewhere.</summary>
    public TextureDesc? EmissiveTexture { get; init; }
}
