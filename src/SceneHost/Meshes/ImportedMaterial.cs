using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// The part of a file's material the renderer uses, in linear RGB: base colour (glTF pbrMetallicRoughness
/// baseColorFactor, OBJ <c>Kd</c>) and emission (glTF emissiveFactor, OBJ <c>Ke</c>), each optionally
/// multiplied by a texture (baseColorTexture / <c>map_Kd</c>, emissiveTexture / <c>map_Ke</c>).
/// </summary>
public sealed record ImportedMaterial
{
    public string Name { get; init; } = "";
    /// <summary>Base colour factor; the texture, when present, is multiplied by it.</summary>
    public Double3 BaseColor { get; init; } = Double3.One;
    /// <summary>Base colour alpha factor (kept for later transparency; the renderer treats surfaces as opaque).</summary>
    public double BaseAlpha { get; init; } = 1;
    public ImportedTexture? BaseColorTexture { get; init; }
    /// <summary>Emissive factor (radiance scale); the texture, when present, is multiplied by it.</summary>
    public Double3 Emission { get; init; }
    public ImportedTexture? EmissiveTexture { get; init; }
}
