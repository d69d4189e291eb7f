#nullable enable
using Godot;
using XPrimeRay.GodotAdapter;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.Addon;

/// <summary>
/// The debug ray bundle in the 3-D world (charter §12, RayBeamRenderer's GetDebugRayBundle): the segment
/// chains of the camera's overlay pixels and their hit normals, drawn as unshaded lines, so the bending is
/// visible from any viewpoint — including another camera.
/// </summary>
[GlobalClass]
public partial class RayBundle3D : Node3D
{
    /// <summary>GrinFilmCamera whose overlay rays are drawn; empty finds the first one.</summary>
    [Export] public NodePath CameraPath { get; set; } = new();
    /// <summary>Colour of the unshaded lines; read when the node enters the tree.</summary>
    [Export] public Color Color { get; set; } = new(1f, 0.6f, 0.1f);
    /// <summary>Length of a drawn hit normal.</summary>
    /// <value>scene length</value>
    [Export] public double NormalLength { get; set; } = 0.2;

    private ImmediateMesh? _mesh;

    public override void _Ready()
    {
        TopLevel = true; // vertices are world positions
        GlobalTransform = Transform3D.Identity;
        _mesh = new ImmediateMesh();
        var material = new StandardMaterial3D { ShadingMode = BaseMaterial3D.ShadingModeEnum.Unshaded, AlbedoColor = Color, VertexColorUseAsAlbedo = false };
        AddChild(new MeshInstance3D { Mesh = _mesh, MaterialOverride = material, CastShadow = GeometryInstance3D.ShadowCastingSetting.Off });
    }

    public override void _Process(double delta)
    {
        if (_mesh is null) return;
        _mesh.ClearSurfaces();
        var camera = GrinFilmCamera.Find(this, CameraPath);
        if (camera?.Overlay is not { } bus) return;
        var vertices = DebugGeometry.LineList(bus.Rays, NormalLength);
        if (vertices.Count < 2) return;
        _mesh.SurfaceBegin(Mesh.PrimitiveType.Lines);
        foreach (Double3 v in vertices) _mesh.SurfaceAddVertex(Conversions.ToVector3(v));
        _mesh.SurfaceEnd();
    }
}
