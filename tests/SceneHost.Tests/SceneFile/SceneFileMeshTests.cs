using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Meshes;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>The scene file's "meshes" table and "mesh" objects, against the committed mesh fixtures.</summary>
public class SceneFileMeshTests
{
    private static readonly string Fixtures = RepositoryFile("tests/SceneHost.Tests/Fixtures/Meshes");

    private static (SceneDescription Scene, IReadOnlyList<MeshInstanceRef> Meshes) LoadMeshes(string json, SceneLoadOptions? options = null) =>
        SceneFileLoader.LoadWithMeshesFromString(json, VirtualPath, Fixtures, options);

    [Fact]
    public void MeshObjectsResolveShareImportsAndComposeTransforms()
    {
        var imported = new List<string>();
        var options = new SceneLoadOptions { ImportMesh = p => { imported.Add(p); return MeshImporter.Import(p); } };
        (SceneDescription scene, IReadOnlyList<MeshInstanceRef> meshes) = LoadMeshes(Header + """
            "materials": { "red": { "baseColor": [0.9, 0.1, 0.1] } },
            "meshes": { "cube": { "file": "cube.obj" }, "sameCube": { "file": "./cube.obj" }, "gcube": { "file": "cube.gltf" } },
            "objects": [
              { "type": "sphere" },
              { "type": "mesh", "name": "a", "mesh": "cube" },
              { "type": "mesh", "mesh": "sameCube", "material": "red" },
              { "type": "mesh", "name": "g", "mesh": "gcube", "transform": { "position": [1, 2, 3] } }
            ] }
            """, options);

        Assert.Single(scene.Primitives);                                  // mesh objects are not primitives
        Assert.Equal(["objects/a", "objects/2", "objects/g"], meshes.Select(m => m.Path));
        Assert.Equal(2, imported.Count);                                  // cube.obj once for both names, cube.gltf once
        Assert.Same(meshes[0].Mesh, meshes[1].Mesh);
        Assert.Equal(Path.Combine(Fixtures, "cube.obj"), meshes[0].SourceFile);
        Assert.Null(meshes[0].MaterialOverride);
        Assert.Equal("red", scene.Materials[meshes[1].MaterialOverride!.Value].Name);

        // Instance transform after the file's node transform: (−½,−½,−½) ↦ +(½,½,½) ↦ +(1,2,3) = (1,2,3), exact in binary.
        (ImportedMesh mesh, Affine3 world, int fileMaterial) = Assert.Single(meshes[2].Parts());
        Assert.Equal(new Double3(1, 2, 3), world.TransformPoint(mesh.GetPosition(0)));
        Assert.Equal("red", meshes[2].Mesh.Materials[fileMaterial].Name);
    }

    [Fact]
    public void MeshPathsResolveAgainstTheSceneFilesFolder()
    {
        string dir = Path.Combine(Path.GetTempPath(), "xprimeray-meshscene-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(Path.Combine(dir, "models"));
        try
        {
            foreach (string f in new[] { "cube.obj", "cube.mtl" }) File.Copy(Path.Combine(Fixtures, f), Path.Combine(dir, "models", f));
            string scenePath = Path.Combine(dir, "scene.json");
            File.WriteAllText(scenePath, Header + "\"meshes\": { \"cube\": { \"file\": \"models/cube.obj\" } }, \"objects\": [ { \"type\": \"mesh\", \"mesh\": \"cube\" } ] }");
            (SceneDescription _, IReadOnlyList<MeshInstanceRef> meshes) = SceneFileLoader.LoadWithMeshes(scenePath);
            Assert.Equal(12, Assert.Single(meshes).Mesh.Meshes[0].TriangleCount);
            // Load is the whole scene: its mesh objects are meshes and instances, not dropped.
            SceneDescription scene = SceneFileLoader.Load(scenePath);
            Assert.Empty(scene.Primitives);
            Assert.Equal(12, Assert.Single(scene.Meshes).Mesh.TriangleCount);
            Assert.Single(scene.MeshInstances);
        }
        finally { Directory.Delete(dir, true); }
    }

    [Fact]
    public void UnknownMeshNameListsTheKnownOnes()
    {
        SceneFileError e = ExpectSingleError(Header + "\"meshes\": { \"cube\": { \"file\": \"cube.obj\" } },\n" +
            "\"objects\": [ { \"type\": \"mesh\", \"mesh\": §\"cub\" } ] }", "$.objects[0].mesh", "unknown mesh 'cub'", baseDirectory: Fixtures);
        Assert.Contains("did you mean 'cube'?", e.Fix);
        Assert.Contains("known meshes: cube", e.Fix);
    }

    [Fact]
    public void MissingMeshFileNamesTheResolvedPath()
    {
        ExpectSingleError(Header + "\"meshes\": { \"t\": { \"file\": §\"models/teapot.glb\" } } }", "$.meshes.t.file",
            $"the mesh file '{Path.GetFullPath(Path.Combine(Fixtures, "models", "teapot.glb"))}' does not exist", baseDirectory: Fixtures);
    }

    [Theory]
    [InlineData("index_out_of_range.obj", "index_out_of_range.obj:11: face index 9 out of range (8 vertices defined so far)")]
    [InlineData("truncated.glb", "truncated.glb: truncated .glb: the header declares 1160 bytes")]
    [InlineData("missing_buffer.gltf", "buffer 0 'data.bin' is missing")]
    public void ImportErrorIsReportedAtTheFileValueOnce(string file, string fragment)
    {
        // The object using the broken mesh adds no second error: the file's own error says it all.
        SceneFileError e = ExpectSingleError(Header + $"\"meshes\": {{ \"bad\": {{ \"file\": §\"{file}\" }} }},\n" +
            "\"objects\": [ { \"type\": \"mesh\", \"mesh\": \"bad\" } ] }", "$.meshes.bad.file", "cannot import the mesh file: ", baseDirectory: Fixtures);
        Assert.Contains(fragment, e.Problem);
    }

    [Fact]
    public void UnsupportedMeshExtensionIsNamed()
    {
        SceneFileError e = ExpectSingleError(Header + "\"meshes\": { \"t\": { \"file\": §\"teapot.stl\" } } }", "$.meshes.t.file",
            "'teapot.stl' is not a mesh file type", baseDirectory: Fixtures);
        Assert.Contains(".gltf, .glb, .obj", e.Fix);
    }

    [Fact]
    public void MeshObjectNeedsAMeshName() =>
        ExpectSingleError(Header + "\"objects\": [ §{ \"type\": \"mesh\", \"name\": \"m\" } ] }", "$.objects[0]", "needs 'mesh'");

    [Fact]
    public void MeshEntryNeedsAFile() =>
        ExpectSingleError(Header + "\"meshes\": { \"t\": §{ } } }", "$.meshes.t", "mesh 't' needs a 'file'");

    [Fact]
    public void UnknownKeyInAMeshObjectSuggestsTheClosest()
    {
        SceneFileError e = ExpectSingleError(Header + "\"meshes\": { \"cube\": { \"file\": \"cube.obj\" } },\n" +
            "\"objects\": [ { \"type\": \"mesh\", \"mesh\": \"cube\", §\"transfrom\": { } } ] }", "$.objects[0].transfrom",
            "unknown key 'transfrom' in a 'mesh' object", baseDirectory: Fixtures);
        Assert.Contains("did you mean 'transform'?", e.Fix);
    }

    [Fact]
    public void UnknownObjectTypeOffersMesh()
    {
        SceneFileError e = ExpectSingleError(Header + "\"objects\": [ { \"type\": §\"mseh\" } ] }", "$.objects[0].type", "unknown object type 'mseh'");
        Assert.Contains("did you mean 'mesh'?", e.Fix);
    }
}
