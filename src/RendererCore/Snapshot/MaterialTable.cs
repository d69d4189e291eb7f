using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>Materials as struct-of-arrays (linear RGB).</summary>
public sealed class MaterialTable
{
    public int Count => BaseColor.Length;
    public string[] Names { get; init; } = [];
    public Double3[] BaseColor { get; init; } = [];
    public MaterialKind[] Kind { get; init; } = [];
    /// <summary>Interior index of each dielectric (1 for other kinds).</summary>
    public double[] Ior { get; init; } = [];
    /// <summary>Path of the field bound to each dielectric's interior, or null (homogeneous, <see cref="Ior"/>; other kinds).</summary>
    public string?[] InteriorField { get; init; } = [];
    public Double3[] Emission { get; init; } = [];
    public bool[] HasChecker { get; init; } = [];
    public Double3[] CheckerColor { get; init; } = [];
    public double[] CheckerScale { get; init; } = [];
    /// <summary>Base-colour texture per material, or null.</summary>
    public TextureDesc?[] BaseColorTexture { get; init; } = [];
    /// <summary>Emissive texture per material, or null.</summary>
    public TextureDesc?[] EmissiveTexture { get; init; } = [];
}
