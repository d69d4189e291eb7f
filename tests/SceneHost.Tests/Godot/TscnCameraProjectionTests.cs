using System.Collections.Generic;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Godot;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>Camera3D.projection maps to camera models instead of being rendered as perspective.</summary>
public class TscnCameraProjectionTests
{
    private static CameraDesc Camera(string properties, out IReadOnlyList<string> warnings) =>
        TscnSceneLoader.LoadFromString("[gd_scene format=3]\n\n[node name=\"Root\" type=\"Node3D\"]\n\n"
            + "[node name=\"Cam\" type=\"Camera3D\" parent=\".\"]\n" + properties, "/virtual/scene.tscn", out warnings).Camera;

    [Fact]
    public void OrthogonalProjectionIsTheOrthographicModelWithGodotsSize()
    {
        CameraDesc c = Camera("projection = 1\nsize = 4.5\n", out var warnings);
        Assert.Empty(warnings);
        Assert.Equal((CameraModelKind.Orthographic, (double?)4.5), (c.Model, c.ViewHeight));
        // KEEP_WIDTH: size spans the width, so the window's height is size × H/W (default film 640×360).
        CameraDesc wide = Camera("projection = 1\nsize = 4\nkeep_aspect = 0\n", out _);
        Assert.Equal(4 * 360 / 640.0, wide.ViewHeight!.Value, 12);
    }

    [Fact]
    public void PerspectiveIsThePinholeAndFrustumIsWarnedAbout()
    {
        CameraDesc c = Camera("fov = 50.0\n", out var warnings);
        Assert.Empty(warnings);
        Assert.Equal((CameraModelKind.Pinhole, (double?)null), (c.Model, c.ViewHeight));
        Camera("projection = 2\n", out var frustum);
        Assert.Contains(frustum, w => w.Contains("frustum"));
    }
}
