using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>One placement of a mesh of an <see cref="ImportedScene"/>: the flattened node hierarchy.</summary>
/// <param name="MeshIndex">Index into <see cref="ImportedScene.Meshes"/>.</param>
/// <param name="WorldFromLocal">The node's world transform in the file's space (parents composed, in double).</param>
/// <param name="NodePath">The node's names from the root, '/'-separated (unnamed nodes as <c>node&lt;index&gt;</c>); the OBJ importer uses the mesh name.</param>
public sealed record ImportedInstance(int MeshIndex, Affine3 WorldFromLocal, string NodePath);
