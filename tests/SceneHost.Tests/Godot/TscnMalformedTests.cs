using System.Collections.Generic;
using System.Linq;
using XPrimeRay.SceneHost.Godot;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>Malformed scenes fail with file:line:column errors that point at the offending text.</summary>
public class TscnMalformedTests
{
    private const string Head = "[gd_scene format=3]\n";

    private static SceneFileException Fail(string text) =>
        Assert.Throws<SceneFileException>(() => TscnSceneLoader.LoadFromString(text, "bad.tscn", out _));

    [Theory]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\ntransform Transform3D(1,0,0,0,1,0,0,0,1,0,0,0)\n", 3, 11, "expected '='")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\ntransform = Transform3D(1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)\n", 3, 13, "needs 12 numbers, found 11")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\nlabel = \"open\nstill open\n", 3, 9, "never closed")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\nitems = [1, 2,\n3\n", 3, 9, "'[' is never closed")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"\n", 2, 1, "not closed")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\nsize = Vector3(1, 2, three)\n", 3, 22, "unknown bare word 'three'")]
    [InlineData("radius = 1\n[gd_scene format=3]\n", 1, 1, "before the first [section]")]
    [InlineData("[gd_scene load_steps=1 format=2]\n[node name=\"A\" type=\"Spatial\"]\n", 1, 1, "format=2")]
    [InlineData("[gd_resource type=\"Environment\" format=3]\n", 1, 1, "resource (.tres)")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\n[node name=\"B\" type=\"Node3D\" parent=\"Nowhere\"]\n", 3, 1, "parent \"Nowhere\"")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\nmesh = SubResource(\"missing\")\n", 3, 8, "SubResource(\"missing\") is not defined")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\n[node name=\"B\" type=\"Node3D\" parent=\".\"]\n[node name=\"B\" type=\"Node3D\" parent=\".\"]\n", 4, 1, "defined twice")]
    [InlineData(Head + "[node name=\"A\" type=\"Node3D\"]\n[node name=\"Z\" type=\"Node3D\"]\n", 3, 1, "second root")]
    [InlineData(Head, 1, 1, "no [node]")]
    public void ErrorsNameTheLineAndColumn(string text, int line, int column, string fragment)
    {
        SceneFileException e = Fail(text);
        Assert.Equal((line, column), (e.Line, e.Column));
        Assert.Contains(fragment, e.Errors[0].Problem);
        Assert.StartsWith($"bad.tscn:{line}:{column}: error: ", e.Message);
        Assert.NotEmpty(e.Errors[0].Fix);
    }

    [Fact]
    public void StructuralErrorsAreAllReportedInLineOrder()
    {
        SceneFileException e = Fail(Head + "[node name=\"A\" type=\"Node3D\"]\nm = ExtResource(\"9\")\n[node name=\"B\" parent=\"X\" type=\"Node3D\"]\nn = SubResource(\"q\")\n");
        Assert.Equal(new[] { 3, 4, 5 }, e.Errors.Select(x => x.Line));
    }

    [Fact]
    public void AMissingFileIsAClearError()
    {
        var e = Assert.Throws<SceneFileException>(() => TscnSceneLoader.Load("/nonexistent/dir/main.tscn", out IReadOnlyList<string> _));
        Assert.Contains("cannot read", e.Message);
    }
}
