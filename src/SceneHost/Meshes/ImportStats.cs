namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// What an import kept and what it skipped on purpose. Every skip here is documented in docs/SCENE_FORMAT.md
/// ("Mesh files"); anything else wrong with a file is a <see cref="MeshImportException"/>.
/// </summary>
public sealed class ImportStats
{
    /// <summary>Meshes in the result.</summary>
    public int Meshes { get; internal set; }
    /// <summary>Triangles in the result, summed over meshes.</summary>
    public int Triangles { get; internal set; }
    /// <summary>Vertices in the result, summed over meshes.</summary>
    public int Vertices { get; internal set; }

    /// <summary>Triangles dropped because their computed normal is exactly zero (repeated or collinear corners): they have no area and can never be hit.</summary>
    public int DegenerateTrianglesSkipped { get; internal set; }
    /// <summary>Meshes dropped because no triangle was left (every triangle degenerate, or none at all).</summary>
    public int EmptyMeshesSkipped { get; internal set; }
    /// <summary>glTF primitives in points or lines modes (0–3): the renderer intersects surfaces only.</summary>
    public int NonTrianglePrimitivesSkipped { get; internal set; }
    /// <summary>OBJ <c>l</c> (line) and <c>p</c> (point) statements.</summary>
    public int LinesAndPointsSkipped { get; internal set; }
    /// <summary>OBJ faces with more than three corners, split as a fan from their first corner.</summary>
    public int PolygonsTriangulated { get; internal set; }
    /// <summary>OBJ <c>usemtl</c> names no loaded .mtl defines (Blender writes e.g. <c>usemtl (null)</c>): those faces use the scene's default material.</summary>
    public int UnknownMaterialsDefaulted { get; internal set; }
    /// <summary>Meshes whose normals were dropped because only some corners had one (shading falls back to face normals).</summary>
    public int PartialNormalsDropped { get; internal set; }
    /// <summary>Meshes whose UVs were dropped because only some corners had one (their textures are not applied).</summary>
    public int PartialUvsDropped { get; internal set; }
    /// <summary>OBJ/MTL statements this importer does not use (e.g. <c>s</c>, <c>Ns</c>, <c>curv</c>), counted, not fatal.</summary>
    public int StatementsIgnored { get; internal set; }
    /// <summary>Textures that use a UV set other than TEXCOORD_0; the material keeps its factor, the texture is dropped.</summary>
    public int TexturesOnOtherUvSetsSkipped { get; internal set; }
}
