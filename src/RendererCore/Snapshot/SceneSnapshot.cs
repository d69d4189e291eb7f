using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>
/// Everything a frame's rendering stages read, immutable for the frame (charter §3.1, §5.1). Arrays are
/// shared, not copied: consumers must treat them as read-only.
/// </summary>
public sealed class SceneSnapshot
{
    public InstanceSOA Instances { get; init; } = InstanceSOA.Empty();
    public FieldEntitySOA Fields { get; init; } = FieldEntitySOA.Empty();
    public PackedParamBuffer FieldParams { get; init; } = PackedParamBuffer.Empty;
    public FieldTLAS? FieldTLAS { get; init; }
    public GeometryEntitySOA Geometry { get; init; } = GeometryEntitySOA.Empty();
    public GeometryTLAS? GeometryTLAS { get; init; }
    /// <summary>One BLAS per <see cref="SceneDescription.Meshes"/> entry, indexed by <see cref="InstanceSOA.MeshId"/>.</summary>
    public TriangleBvh[] Meshes { get; init; } = [];
    /// <summary>
    /// Length of the diagonal of everything bounded in the scene (finite instance boxes, field boxes, the camera
    /// position); at least 1. Tolerances relative to the scene's size multiply this.
    /// </summary>
    public double SceneScale { get; init; } = 1;
    public CurvatureBoundGrid CurvatureGrid { get; init; } = CurvatureBoundGrid.Empty;
    /// <summary>Cached n/∇n grid when the render settings ask for one.</summary>
    public CachedFieldGrid? FieldGrid { get; init; }
    public MaterialTable Materials { get; init; } = new();
    public CameraDesc Camera { get => _camera; init => _camera = value; }
    private CameraDesc _camera = new();
    public LightDesc Light { get; init; } = new();
    public BackgroundDesc Background { get; init; } = new();
    public RenderSettingsDesc Render { get; init; } = new();
    /// <summary>Tier-2 spacetime of the scene; null for Tier-0 (GRIN) scenes.</summary>
    public MetricDesc? Metric { get; init; }
    /// <summary>The other universes and the wormholes (null: one universe).</summary>
    public AtlasSnapshot? Atlas { get; init; }
    /// <summary>The authored fields (e.g. medium velocities for the Gordon transport), in authoring order.</summary>
    public System.Collections.Generic.IReadOnlyList<FieldSourceDesc> FieldSources { get; init; } = [];
    public string Name { get; init; } = "scene";

    /// <summary>This snapshot seen by another camera (everything else shared): a wormhole mouth's compositing film.</summary>
    public SceneSnapshot WithCamera(CameraDesc camera)
    {
        var copy = (SceneSnapshot)MemberwiseClone();
        copy._camera = camera;
        return copy;
    }

    /// <summary>
    /// Per material: for a dielectric with a field inside, this snapshot with that field as its only field (same
    /// geometry, materials and settings), whose transport carries the rays inside the object; null otherwise.
    /// </summary>
    public SceneSnapshot?[] InteriorMedia { get; init; } = [];

    /// <summary>The medium inside material <paramref name="material"/>'s objects, or null for homogeneous glass and other kinds.</summary>
    public SceneSnapshot? InteriorOf(int material) => material < InteriorMedia.Length ? InteriorMedia[material] : null;

    /// <summary>The refractive index of this snapshot's fields.</summary>
    public FieldSystem FieldSystem => new(Fields, FieldParams, FieldTLAS);

    /// <summary>Union of all enabled fields' world boxes (empty without fields): outside it n ≡ 1.</summary>
    public Common.Aabb3 FieldRegion { get; init; } = Common.Aabb3.Empty;
}
