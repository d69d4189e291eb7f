using System;
using System.Collections.Generic;
using System.Numerics;
using SharpGLTF.Schema2;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Images;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>glTF materials → <see cref="ImportedMaterial"/>: baseColor and emissive factors and textures, images decoded once each.</summary>
internal static class GltfMaterials
{
    public static List<ImportedMaterial> Read(ModelRoot model, string path, ImportStats stats)
    {
        var decoded = new Dictionary<int, ImportedTexture>();
        var result = new List<ImportedMaterial>();
        foreach (Material m in model.LogicalMaterials)
        {
            string name = string.IsNullOrEmpty(m.Name) ? $"material{m.LogicalIndex}" : m.Name;
            MaterialChannel? baseColor = m.FindChannel("BaseColor");
            MaterialChannel? emissive = m.FindChannel("Emissive");
            Vector4 bc = baseColor?.Color ?? Vector4.One;
            Vector4 em = emissive?.Color ?? Vector4.Zero;
            result.Add(new ImportedMaterial
            {
                Name = name,
                BaseColor = new Double3(bc.X, bc.Y, bc.Z),
                BaseAlpha = bc.W,
                BaseColorTexture = Texture(baseColor, $"material {m.LogicalIndex} baseColorTexture", decoded, path, stats),
                Emission = new Double3(em.X, em.Y, em.Z),
                EmissiveTexture = Texture(emissive, $"material {m.LogicalIndex} emissiveTexture", decoded, path, stats),
            });
        }
        return result;
    }

    private static ImportedTexture? Texture(MaterialChannel? channel, string where, Dictionary<int, ImportedTexture> decoded,
        string path, ImportStats stats)
    {
        if (channel?.Texture is not { } texture) return null;
        if (channel.Value.TextureCoordinate != 0) { stats.TexturesOnOtherUvSetsSkipped++; return null; }
        if (texture.PrimaryImage is not { } image)
            throw new MeshImportException(path, null, $"{where}: texture {texture.LogicalIndex} has no image");
        if (decoded.TryGetValue(image.LogicalIndex, out ImportedTexture? cached)) return cached;
        string source = $"image {image.LogicalIndex}" + (string.IsNullOrEmpty(image.Content.SourcePath) ? " (embedded)" : $" '{image.Content.SourcePath}'");
        byte[] bytes = image.Content.Content.ToArray();
        try
        {
            var t = new ImportedTexture(source, ImageLoader.Decode(bytes, source));
            decoded[image.LogicalIndex] = t;
            return t;
        }
        catch (ImageLoadException e)
        {
            throw new MeshImportException(path, null, $"{where}: {source} cannot be decoded: {e.Reason}", e);
        }
    }
}
