using System.Text.Json.Serialization;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// <see cref="PartManifest"/>'s JSON form, generated at compile time: the Native AOT CLI trims the metadata that
/// reflection-based serialization would need (a native merge could not read its parts' manifests otherwise).
/// </summary>
[JsonSourceGenerationOptions(PropertyNamingPolicy = JsonKnownNamingPolicy.CamelCase, WriteIndented = true,
    DefaultIgnoreCondition = JsonIgnoreCondition.WhenWritingNull)]
[JsonSerializable(typeof(PartManifest))]
internal sealed partial class PartManifestJson : JsonSerializerContext;
