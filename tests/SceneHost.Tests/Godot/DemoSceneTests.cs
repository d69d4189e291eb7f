using System;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.SceneHost.Godot;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>The demo project's main.tscn, read without Godot: the expected lens, meshes, camera and light.</summary>
public class DemoSceneTests
{
    private static string DemoScene()
    {
        for (var d = new DirectoryInfo(AppContext.BaseDirectory); d is not null; d = d.Parent)
            if (File.Exists(Path.Combine(d.FullName, "xPRIMEray.slnx"))) return Path.Combine(d.FullName, "godot", "main.tscn");
        throw new InvalidOperationException("repository root not found above " + AppContext.BaseDirectory);
    }

    [Fact]
    public void DemoLoadsIntoTheExpectedDescription()
    {
        SceneDescription d = TscnSceneLoader.Load(DemoScene(), out var warnings);
        Assert.Empty(warnings);
        Assert.Equal("main", d.Name);

        FieldSourceDesc lens = d.Fields.Single();
        Assert.Equal("fields/Main/Lens", lens.Path);
        Assert.Equal((FieldCurveType.Power, 1.0, 2.0, 0.9, 0.25), (lens.Curve, lens.A, lens.B, lens.ROuter, lens.Amplitude));
        Assert.Equal(new Double3(0, 1, 2.5), lens.WorldFromLocal.T);

        Assert.Equal(new[] { "objects/Main/Objects/Ball", "objects/Main/Objects/Crate", "objects/Main/Objects/Floor" }, d.Primitives.Select(p => p.Path));
        Assert.Equal(new[] { PrimitiveKind.Sphere, PrimitiveKind.Box, PrimitiveKind.Box }, d.Primitives.Select(p => p.Kind));
        Assert.Equal(new Double3(0.5, 1, -1), d.Primitives[0].WorldFromLocal.TransformPoint(new Double3(1, 0, 0)));
        Assert.Equal(5, d.Materials.Count); // default + red, blue, floor grey + the torus's glTF gold
        MeshInstanceDesc torus = d.MeshInstances.Single();
        Assert.Equal("objects/Main/Objects/Torus", torus.Path);
        Assert.Equal(new Double3(-1.2, 1, -1), torus.WorldFromLocal.T);
        Assert.Equal(32 * 12 * 2, d.Meshes[torus.MeshIndex].Mesh.TriangleCount);
        Assert.True(d.Materials[d.Primitives[0].MaterialIndex].BaseColor.X > 0.7); // red ball: sRGB 0.9 → linear 0.787

        Assert.Equal((320, 180, 50.0), (d.Camera.Width, d.Camera.Height, d.Camera.FovYDegrees));
        Assert.Equal(new Double3(0, 1, 5), d.Camera.WorldFromCamera.T);
        // −Z of the Sun's basis; the .tscn writes 6 decimals, and renormalising them moves components by < 1e-6.
        Assert.True((d.Light.Direction - new Double3(0, -0.766044, -0.642788)).Length() < 1e-6);
        Assert.Equal(1.2, d.Light.Intensity);
        Assert.Equal(BackgroundKind.Solid, d.Background.Kind);
    }

    [Fact]
    public void DemoBuildsAndItsLensHasTheAuthoredIndex()
    {
        SceneSnapshot s = SnapshotBuilder.Build(TscnSceneLoader.Load(DemoScene(), out _));
        // Power curve at the centre (u = 0): n = 1 + amplitude·(a·1^b + c) = 1.25; PackedParamBuffer stores floats (1e-6).
        Assert.Equal(1.25, s.FieldSystem.IndexAt(new Double3(0, 1, 2.5), out _), 6);
        Assert.Equal(1.0, s.FieldSystem.IndexAt(new Double3(0, 1, 3.5), out _), 12); // outside ROuter: vacuum
    }

    [Fact]
    public void DemoRendersWithLensPixelsThatHitTheBall()
    {
        // A tiny render through the same pipeline as `xprimeray render`: the centre ray passes the lens and must hit the ball.
        SceneDescription d = TscnSceneLoader.Load(DemoScene(), out _);
        d = d with { Camera = d.Camera with { Width = 32, Height = 18 } };
        var film = new CoreBackend().RenderFrame(d, new XPrimeRay.RendererCore.Film.RenderOptions { Threads = 2 }, new XPrimeRay.RendererCore.Telemetry.RenderStats());
        int centre = 9 * 32 + 16;
        Assert.Equal(d.Primitives.ToList().FindIndex(p => p.Path.EndsWith("Ball")), film.InstanceId[centre]);
    }
}
