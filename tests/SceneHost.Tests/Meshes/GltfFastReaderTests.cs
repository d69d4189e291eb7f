using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Runtime.InteropServices;
using System.Text;
using XPrimeRay.SceneHost.Meshes;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.SceneFile;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Meshes;

/// <summary>
/// The fast glTF reader against the SharpGLTF path it stands in for (the oracle): on every glTF file in the repository and
/// on generated files that exercise what it covers, both give the same meshes, materials, instances and counts bit for bit,
/// or the same error; what it does not cover goes to SharpGLTF, and malformed files are refused with a named defect.
/// </summary>
public class GltfFastReaderTests
{
    /// <summary>The repository's glTF files the fast path must cover (the rest of its files use textures and go to SharpGLTF).</summary>
    private static readonly string[] Covered = ["cube.gltf", "degenerate.gltf", "hierarchy.gltf", "index_out_of_range.gltf", "nan_vertex.gltf", "torus.glb"];

    [Fact]
    public void EveryGltfInTheRepositoryReadsTheSameThroughBothReaders()
    {
        string root = SceneFileTestSupport.RepositoryFile(".");
        var files = Directory.EnumerateFiles(root, "*.*", SearchOption.AllDirectories)
            .Where(f => f.EndsWith(".gltf", StringComparison.OrdinalIgnoreCase) || f.EndsWith(".glb", StringComparison.OrdinalIgnoreCase))
            .Where(f => !f.Split(Path.DirectorySeparatorChar).Any(part => part is "bin" or "obj" or ".git" or ".godot"))
            .ToList();
        var fast = new List<string>();
        foreach (string file in files)
        {
            Reader reader = Compare(file);
            if (reader == Reader.Fast) fast.Add(Path.GetFileName(file));
            else if (reader == Reader.SharpGltf) Assert.Contains("\"images\"", Encoding.UTF8.GetString(File.ReadAllBytes(file))); // declined only for textures here
        }
        foreach (string name in Covered) Assert.Contains(name, fast);
    }

    [Theory]
    [InlineData(5121, 4, false, false)] // unsigned byte indices, triangles
    [InlineData(5123, 5, true, false)]  // unsigned short, strip, interleaved (strided) POSITION / NORMAL / TEXCOORD_0
    [InlineData(5125, 6, true, true)]   // unsigned int, fan, interleaved, and the buffer as a data URI in a .gltf
    [InlineData(0, 4, false, true)]     // no indices
    public void GeneratedFilesReadTheSameThroughBothReaders(int indexType, int mode, bool interleaved, bool dataUri)
    {
        using var dir = new TempDirectory();
        string path = TestGltf.Write(dir.Path, indexType, mode, interleaved, dataUri);
        Assert.Equal(Reader.Fast, Compare(path));
        ImportedScene s = MeshImporter.Import(path);
        Assert.Equal(2, s.Instances.Count); // a TRS parent and its matrix child both hold the mesh
        Assert.Equal(interleaved, s.Meshes[0].HasNormals && s.Meshes[0].HasUvs);
    }

    [Theory]
    [InlineData("\"count\":9,\"type\":\"VEC3\"", "\"count\":99,\"type\":\"VEC3\"")]  // POSITION overruns its buffer view
    [InlineData("\"byteLength\":108,", "\"byteLength\":1008,")]                          // a buffer view overruns its buffer
    [InlineData("\"children\":[1]", "\"children\":[1,0]")]                              // a node is its own ancestor
    [InlineData("\"componentType\":5126", "\"componentType\":5127")]                   // not a component type
    [InlineData("\"mesh\":0", "\"mesh\":7")]                                           // no such mesh
    public void MalformedFilesAreRefusedWithANamedDefect(string find, string replace)
    {
        using var dir = new TempDirectory();
        string path = TestGltf.Write(dir.Path, 5123, 4, false, dataUri: true);
        string text = File.ReadAllText(path);
        Assert.Contains(find, text);
        File.WriteAllText(path, text.Replace(find, replace));
        MeshImportException e = Assert.Throws<MeshImportException>(() => MeshImporter.Import(path));
        Assert.StartsWith(path + ": ", e.Message);
        Assert.True(e.Problem.Length > 10, e.Problem);
    }

    [Fact]
    public void AnIndexOutOfRangeIsNamedByAccessorAndElementOnTheFastPath()
    {
        using var dir = new TempDirectory();
        string path = TestGltf.Write(dir.Path, 5123, 4, false, dataUri: true, badIndex: 3);
        Assert.Equal(Reader.Fast, Compare(path));
        MeshImportException e = Assert.Throws<MeshImportException>(() => MeshImporter.Import(path));
        Assert.Equal("accessor 1 (indices of mesh 0 'generated' primitive 0) has index 40 at element 3, out of range (9 vertices)", e.Problem);
    }

    private enum Reader { Fast, SharpGltf, Preflight }

    /// <summary>Reads <paramref name="file"/> both ways and asserts the same outcome; says which reader <see cref="MeshImporter"/> uses.</summary>
    private static Reader Compare(string file)
    {
        using var source = GltfSource.Open(file, "glTF file");
        ReadOnlyMemory<byte> json;
        bool isGlb;
        try
        {
            json = GltfPreflight.Json(source.Head, source.Length, file, out isGlb);
            GltfPreflight.CheckReferences(json, file, isGlb);
        }
        catch (MeshImportException) { return Reader.Preflight; } // refused before either reader runs
        (ImportedScene? fast, string? fastError) = Outcome(() => GltfFastReader.TryRead(source, json, isGlb, file));
        (ImportedScene? sharp, string? sharpError) = Outcome(() => GltfImporter.ImportWithSharpGltf(file));
        if (fast is null && fastError is null) return Reader.SharpGltf; // declined
        Assert.Equal(sharpError, fastError);
        if (fast is not null) AssertSame(sharp!, fast, file);
        return Reader.Fast;
    }

    private static (ImportedScene?, string?) Outcome(Func<ImportedScene?> read)
    {
        try { return (read(), null); }
        catch (MeshImportException e) { return (null, e.Message); }
    }

    private static void AssertSame(ImportedScene expected, ImportedScene actual, string file)
    {
        Assert.Equal(expected.Meshes.Count, actual.Meshes.Count);
        for (int i = 0; i < expected.Meshes.Count; i++)
        {
            ImportedMesh e = expected.Meshes[i], a = actual.Meshes[i];
            Assert.Equal(e.Name, a.Name);
            Assert.Equal(e.MaterialIndex, a.MaterialIndex);
            Assert.True(Bits(e.Positions.Span).SequenceEqual(Bits(a.Positions.Span)), $"{file}: positions of mesh {i}");
            Assert.True(Bits(e.Normals.Span).SequenceEqual(Bits(a.Normals.Span)), $"{file}: normals of mesh {i}");
            Assert.True(Bits(e.Uvs.Span).SequenceEqual(Bits(a.Uvs.Span)), $"{file}: uvs of mesh {i}");
            Assert.True(e.Indices.Span.SequenceEqual(a.Indices.Span), $"{file}: indices of mesh {i}");
        }
        Assert.Equal(expected.Materials, actual.Materials); // records: every factor equal, no textures on either
        Assert.Equal(expected.Instances.Count, actual.Instances.Count);
        for (int i = 0; i < expected.Instances.Count; i++)
        {
            ImportedInstance e = expected.Instances[i], a = actual.Instances[i];
            Assert.Equal((e.MeshIndex, e.NodePath), (a.MeshIndex, a.NodePath));
            var (x, y) = (e.WorldFromLocal, a.WorldFromLocal);
            Assert.Equal([x.M00, x.M01, x.M02, x.M10, x.M11, x.M12, x.M20, x.M21, x.M22, x.T.X, x.T.Y, x.T.Z],
                         [y.M00, y.M01, y.M02, y.M10, y.M11, y.M12, y.M20, y.M21, y.M22, y.T.X, y.T.Y, y.T.Z]);
        }
        Assert.Equal(Counts(expected.Stats), Counts(actual.Stats));
    }

    private static ReadOnlySpan<byte> Bits(ReadOnlySpan<float> values) => MemoryMarshal.AsBytes(values);

    private static int[] Counts(ImportStats s) =>
    [
        s.Meshes, s.Triangles, s.Vertices, s.DegenerateTrianglesSkipped, s.EmptyMeshesSkipped, s.NonTrianglePrimitivesSkipped,
        s.PartialNormalsDropped, s.PartialUvsDropped, s.TexturesOnOtherUvSetsSkipped,
    ];
}
