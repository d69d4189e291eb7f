using System.Collections.Generic;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// Host-independent authored scene: what a scene file or a Godot tree says. Snapshot building turns it
/// into the immutable, data-oriented <c>SceneSnapshot</c>.
/// </summary>
public sealed record SceneDescription
{
    public string Name { get; init; } = "scene";
    public CameraDesc Camera { get; init; } = new();
    public IReadOnlyList<FieldSourceDesc> Fields { get; init; } = [];
    public IReadOnlyList<PrimitiveDesc> Primitives { get; init; } = [];
    /// <summary>Triangle meshes by index, each built into one BLAS.</summary>
    public IReadOnlyList<MeshDesc> Meshes { get; init; } = [];
    /// <summary>Placements of <see cref="Meshes"/>; their paths share one namespace with <see cref="Primitives"/>' paths.</summary>
    public IReadOnlyList<MeshInstanceDesc> MeshInstances { get; init; } = [];
    /// <summary>Materials by index; index 0 always exists.</summary>
    public IReadOnlyList<MaterialDesc> Materials { get; init; } = [new MaterialDesc()];
    public LightDesc Light { get; init; } = new();
    public BackgroundDesc Background { get; init; } = new();
    public RenderSettingsDesc Render { get; init; } = new();
    /// <summary>The spacetime light follows (Tier 2); null: Euclidean space with GRIN fields (Tiers 0–1).</summary>
    public MetricDesc? Metric { get; init; }
    /// <summary>Other universes and the wormholes joining them to this one (null: a single universe).</summary>
    public AtlasDesc? Atlas { get; init; }
}
