using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>
/// A snapshot under construction: the entity arrays from <see cref="SnapshotBuilder.Entities"/> plus the
/// acceleration structures, each built by its own stage. The TLAS stages are independent of each other
/// and of the BLAS stages (<see cref="BuildBlas"/>, one per mesh, independent of each other: instance boxes
/// come from the meshes' vertices, not from their BVHs); the curvature and field grids read the fields (and
/// use the field TLAS when it is already built). Every snapshot builds its TLASes anew (a rebuild per frame,
/// no refit), which is what moving instances need and costs O(n log n) in the instance count.
/// </summary>
public sealed class SnapshotStages
{
    /// <summary>Cells on the longest axis of the curvature grid.</summary>
    public const int CurvatureGridCells = 24;

    private readonly SceneDescription _scene;
    private readonly FieldEntitySOA _fields;
    private readonly PackedParamBuffer _parameters;
    private readonly InstanceSOA _instances;
    private readonly GeometryEntitySOA _geometry;
    private readonly MaterialTable _materials;
    private readonly Aabb3 _region;
    private readonly double _sceneScale;
    private readonly TriangleBvh?[] _blas;
    private readonly TriangleBvhBuildOptions _blasOptions;
    private FieldTLAS? _fieldTlas;
    private GeometryTLAS? _geometryTlas;
    private CurvatureBoundGrid _curvature = CurvatureBoundGrid.Empty;
    private CachedFieldGrid? _fieldGrid;

    internal SnapshotStages(SceneDescription scene, FieldEntitySOA fields, PackedParamBuffer parameters,
        InstanceSOA instances, GeometryEntitySOA geometry, MaterialTable materials, Aabb3 region, double sceneScale,
        int maxThreads)
    {
        _blasOptions = maxThreads == TriangleBvhBuildOptions.Default.MaxDegreeOfParallelism
            ? TriangleBvhBuildOptions.Default
            : new TriangleBvhBuildOptions { MaxDegreeOfParallelism = maxThreads };
        _scene = scene; _fields = fields; _parameters = parameters; _instances = instances;
        _geometry = geometry; _materials = materials; _region = region; _sceneScale = sceneScale;
        _blas = new TriangleBvh?[scene.Meshes.Count];
    }

    /// <summary>Fields bound to dielectrics' interiors, each assembled into its own medium snapshot.</summary>
    internal InteriorFieldSet[] Interiors { get; init; } = [];

    /// <summary>Number of BLAS stages (<see cref="BuildBlas"/>), one per mesh.</summary>
    public int MeshCount => _blas.Length;

    /// <summary>Most threads one BLAS build may use (the render's <c>--threads</c>; −1: every core).</summary>
    public int MaxThreads => _blasOptions.MaxDegreeOfParallelism;

    /// <summary>
    /// Builds the BLAS of mesh <paramref name="mesh"/> on at most <see cref="MaxThreads"/> threads; stages of different
    /// meshes may run concurrently.
    /// </summary>
    public void BuildBlas(int mesh) => _blas[mesh] = TriangleBvh.Build(_scene.Meshes[mesh].Mesh, _blasOptions);

    private FieldSystem Fields => new(_fields, _parameters, _fieldTlas);

    // A hair of padding so that points on a support boundary fall inside the grids.
    private Aabb3 GridRegion => _region.IsEmpty ? _region : _region.Expanded(1e-9 * (1 + _region.Extent.MaxComponent()));

    public void BuildFieldTlas() => _fieldTlas = _fields.Count > 0 ? new FieldTLAS(_fields.WorldBounds) : null;

    public void BuildGeometryTlas() => _geometryTlas = _geometry.Count > 0 ? new GeometryTLAS(_geometry.WorldBounds) : null;

    public void BuildCurvatureGrid() => _curvature = CurvatureBoundGrid.Build(Fields, GridRegion, CurvatureGridCells);

    public void BuildFieldGrid() => _fieldGrid = _scene.Render.UseFieldGrid && !_region.IsEmpty
        ? CachedFieldGrid.Build(Fields, GridRegion, _scene.Render.FieldGridResolution)
        : null;

    /// <summary>The immutable snapshot from every stage built so far; BLASes not built yet are built here, serially.</summary>
    public SceneSnapshot Assemble()
    {
        for (int m = 0; m < _blas.Length; m++) if (_blas[m] is null) BuildBlas(m);
        return AssembleBuilt();
    }

    private SceneSnapshot AssembleBuilt()
    {
        var media = new SceneSnapshot?[_materials.Count];
        TriangleBvh[] meshes = System.Array.ConvertAll(_blas, b => b!);
        foreach (InteriorFieldSet set in Interiors)
        {
            FieldTLAS tlas = new(set.Fields.WorldBounds);
            Aabb3 region = (set.Fields.Flags[0] & FieldFlags.Disabled) == 0 ? set.Fields.WorldBounds[0] : Aabb3.Empty;
            Aabb3 grid = region.IsEmpty ? region : region.Expanded(1e-9 * (1 + region.Extent.MaxComponent()));
            var field = new FieldSystem(set.Fields, set.Parameters, tlas);
            SceneSnapshot medium = Snapshot(set.Fields, set.Parameters, tlas, region, CurvatureBoundGrid.Build(field, grid, CurvatureGridCells), null, meshes, media, primary: false);
            for (int m = 0; m < _materials.Count; m++)
                if (_materials.InteriorField[m] == set.Path) media[m] = medium;
        }
        return Snapshot(_fields, _parameters, _fieldTlas, _region, _curvature, _fieldGrid, meshes, media, primary: true);
    }

    private SceneSnapshot Snapshot(FieldEntitySOA fields, PackedParamBuffer parameters, FieldTLAS? tlas, Aabb3 region, CurvatureBoundGrid curvature,
        CachedFieldGrid? fieldGrid, TriangleBvh[] meshes, SceneSnapshot?[] media, bool primary) => new()
    {
        Name = _scene.Name,
        Fields = fields,
        FieldParams = parameters,
        FieldTLAS = tlas,
        FieldRegion = region,
        InteriorMedia = media,
        Instances = _instances,
        Geometry = _geometry,
        GeometryTLAS = _geometryTlas,
        Meshes = meshes,
        SceneScale = _sceneScale,
        CurvatureGrid = curvature,
        FieldGrid = fieldGrid,
        Materials = _materials,
        Camera = _scene.Camera,
        Light = _scene.Light,
        Background = _scene.Background,
        Render = _scene.Render,
        Metric = _scene.Metric,
        FieldSources = _scene.Fields,
        // A medium snapshot only carries rays inside a glass object of this universe.
        Atlas = primary && _scene.Atlas is not null ? AtlasSnapshot.Build(_scene, MaxThreads) : null,
    };
}
