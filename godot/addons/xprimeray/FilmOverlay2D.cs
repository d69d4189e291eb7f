#nullable enable
using System.Collections.Generic;
using Godot;
using XPrimeRay.GodotAdapter;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.Addon;

/// <summary>
/// Screen-space debug overlay (charter §11–§12): the curved rays of the camera's overlay pixels, projected
/// through the camera, and the hit normals where they land. Set OverlayColumns/Rows on the camera.
/// </summary>
[GlobalClass]
public partial class FilmOverlay2D : Control
{
    /// <summary>GrinFilmCamera whose overlay rays are drawn, and through which they are projected; empty finds the first one.</summary>
    [Export] public NodePath CameraPath { get; set; } = new();
    /// <summary>Colour of the projected ray chains.</summary>
    [Export] public Color RayColor { get; set; } = new(1f, 0.8f, 0.2f, 0.8f);
    /// <summary>Colour of the hit normals.</summary>
    [Export] public Color NormalColor { get; set; } = new(0.2f, 1f, 0.4f, 0.9f);
    /// <summary>Length of a drawn hit normal.</summary>
    /// <value>scene length</value>
    [Export] public double NormalLength { get; set; } = 0.2;
    /// <summary>Draw the rays' segment chains.</summary>
    [Export] public bool ShowRays { get; set; } = true;
    /// <summary>Draw the normals where rays hit a surface.</summary>
    [Export] public bool ShowNormals { get; set; } = true;

    public override void _Ready() => SetAnchorsPreset(LayoutPreset.FullRect);

    public override void _Process(double delta) => QueueRedraw();

    public override void _Draw()
    {
        var camera = GrinFilmCamera.Find(this, CameraPath);
        if (camera?.Overlay is not { } bus) return;
        var points = new List<Vector2>();
        foreach (DebugRay ray in bus.Rays)
        {
            if (ShowRays)
            {
                points.Clear();
                foreach (RaySeg s in ray.Chain)
                {
                    if (points.Count == 0) Add(camera, s.A, points);
                    Add(camera, s.B, points);
                }
                if (points.Count >= 2) DrawPolyline(points.ToArray(), RayColor, 1.5f, true);
            }
            if (ShowNormals && ray.Hit)
            {
                Double3 tip = ray.HitPosition + ray.HitNormal * NormalLength;
                var ends = new List<Vector2>();
                Add(camera, ray.HitPosition, ends);
                Add(camera, tip, ends);
                if (ends.Count == 2) DrawLine(ends[0], ends[1], NormalColor, 2f, true);
            }
        }
    }

    /// <summary>Points behind the camera cannot be projected; they break the line instead.</summary>
    private static void Add(Camera3D camera, Double3 p, List<Vector2> into)
    {
        var v = Conversions.ToVector3(p);
        if (!camera.IsPositionBehind(v)) into.Add(camera.UnprojectPosition(v));
    }
}
