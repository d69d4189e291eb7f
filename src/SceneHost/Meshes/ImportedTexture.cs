using XPrimeRay.SceneHost.Images;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>A decoded texture in linear RGB (8-bit sources are sRGB-decoded by <see cref="ImageLoader"/>; alpha is dropped).</summary>
/// <param name="Source">Where it came from, for messages: a file path, or e.g. <c>image 0 (embedded)</c>.</param>
/// <param name="Image">The pixels, top row first; UV (0, 0) is the top-left corner (see <see cref="ImportedMesh.Uvs"/>).</param>
public sealed record ImportedTexture(string Source, LinearRgbImage Image);
