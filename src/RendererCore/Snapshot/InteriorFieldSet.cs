using XPrimeRay.RendererCore.Fields;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>
/// A field bound to dielectrics' interiors (a material's <see cref="Scene.MaterialDesc.InteriorField"/>), packed on its
/// own: it is no part of the scene's field system, so it bends no ray outside the objects it fills.
/// </summary>
internal sealed record InteriorFieldSet(string Path, FieldEntitySOA Fields, PackedParamBuffer Parameters);
