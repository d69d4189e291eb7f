using System.Collections.Generic;
using System.IO;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Godot;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.Output;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>WormholeMouth3D in a .tscn → the scene's atlas: the node is mouth A, FarScene the far universe, FarTransform mouth B.</summary>
public class TscnWormholeTests
{
    private const string Head = "[gd_scene format=3]\n\n[ext_resource type=\"Script\" path=\"res://addons/xprimeray/WormholeMouth3D.cs\" id=\"1_m\"]\n"
        + "[ext_resource type=\"PackedScene\" path=\"res://far.tscn\" id=\"2_far\"]\n\n[node name=\"Root\" type=\"Node3D\"]\n\n";

    private static SceneDescription LoadIn(TempDirectory dir, string text) => TscnSceneLoader.LoadFromString(text, dir.File("main.tscn"), out _);

    [Fact]
    public void DemoMapsToTwoUniversesJoinedAtTheNodes()
    {
        SceneDescription d = TscnSceneLoader.Load(RepositoryFile("godot/wormhole.tscn"), out _);
        AtlasDesc atlas = Assert.IsType<AtlasDesc>(d.Atlas);
        Assert.Equal(2, atlas.UniverseCount);
        Assert.Equal(4, atlas.Universes[0].Primitives.Count);
        WormholeDesc w = Assert.Single(atlas.Wormholes);
        Assert.Equal((0.3, 1.2, 1.0), (w.HalfLength, w.FlareWidth, w.Rho));
        Assert.Equal(new Double3(0, 1.8, 0), w.A.Placement.T);
        // FarTransform turns mouth B half round about +Y.
        Assert.Equal(new Double3(0, 1.8, 0), w.B.Placement.T);
        Assert.Equal(-1, w.B.Placement.M00);
        Assert.Equal(-1, w.B.Placement.M22);
    }

    [Fact]
    public void WhatTheFarSceneSkipsIsReportedByTheMouth()
    {
        using var dir = new TempDirectory();
        // The far scene's OmniLight3D cannot light an atlas universe (no shadow ray starts at its surfaces); its warning
        // reaches the main scene's list, named by the mouth and the far scene. A far scene needs no camera of its own.
        File.WriteAllText(dir.File("far.tscn"), "[gd_scene format=3]\n\n[node name=\"Far\" type=\"Node3D\"]\n\n[node name=\"Lamp\" type=\"OmniLight3D\" parent=\".\"]\n");
        SceneDescription d = TscnSceneLoader.LoadFromString(Head + "[node name=\"M\" type=\"Node3D\" parent=\".\"]\nscript = ExtResource(\"1_m\")\nFarScene = ExtResource(\"2_far\")\n",
            dir.File("main.tscn"), out IReadOnlyList<string> warnings);
        Assert.Empty(d.Atlas!.Universes[0].Light.Points);
        Assert.Contains(warnings, w => w.Contains("FarScene") && w.Contains("Far/Lamp (OmniLight3D)") && w.Contains("skipped"));
        Assert.DoesNotContain(warnings, w => w.Contains("FarScene") && w.Contains("no Camera3D"));
    }

    [Fact]
    public void UniformScaleBecomesTheMouthScaleAndANonUniformOneIsAnError()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("far.tscn"), "[gd_scene format=3]\n\n[node name=\"Far\" type=\"Node3D\"]\n");
        SceneDescription d = LoadIn(dir, Head + "[node name=\"M\" type=\"Node3D\" parent=\".\"]\ntransform = Transform3D(2, 0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0)\n"
            + "script = ExtResource(\"1_m\")\nFarScene = ExtResource(\"2_far\")\n");
        Assert.Equal(2, d.Atlas!.Wormholes[0].A.Scale);
        var e = Assert.Throws<SceneFileException>(() => LoadIn(dir, Head + "[node name=\"M\" type=\"Node3D\" parent=\".\"]\n"
            + "transform = Transform3D(2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0)\nscript = ExtResource(\"1_m\")\nFarScene = ExtResource(\"2_far\")\n"));
        Assert.Contains("one uniform scale", e.Message);
    }

    [Fact]
    public void MouthWithoutAFarSceneIsAnError()
    {
        using var dir = new TempDirectory();
        var e = Assert.Throws<SceneFileException>(() => LoadIn(dir, Head + "[node name=\"M\" type=\"Node3D\" parent=\".\"]\nscript = ExtResource(\"1_m\")\n"));
        Assert.Contains("FarScene is not set", e.Message);
    }

    [Fact]
    public void FarSceneMayNotHoldMouthsOfItsOwn()
    {
        using var dir = new TempDirectory();
        // far.tscn points at itself: refused, and not followed.
        File.WriteAllText(dir.File("far.tscn"), Head + "[node name=\"M\" type=\"Node3D\" parent=\".\"]\nscript = ExtResource(\"1_m\")\nFarScene = ExtResource(\"2_far\")\n");
        var e = Assert.Throws<SceneFileException>(() => LoadIn(dir, Head + "[node name=\"M\" type=\"Node3D\" parent=\".\"]\nscript = ExtResource(\"1_m\")\nFarScene = ExtResource(\"2_far\")\n"));
        Assert.Contains("holds a WormholeMouth3D of its own", e.Message);
    }
}
