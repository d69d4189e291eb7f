using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>A placement of <see cref="SceneDescription.Meshes"/>[<see cref="MeshIndex"/>] with its own transform and material.</summary>
public sealed record MeshInstanceDesc
{
    /// <summary>Entity path; instances (primitives and meshes together) are ordered by the ordinal order of paths.</summary>
    public string Path { get; init; } = "";
    public int MeshIndex { get; init; }
    public Affine3 WorldFromLocal { get; init; } = Affine3.Identity;
    /// <summary>Index into <see cref="SceneDescription.Materials"/>.</summary>
    public int MaterialIndex { get; init; }
}
