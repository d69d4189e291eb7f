using System;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Meshes;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Meshes;

public class GltfImporterTests
{
    // Quaternion components and matrices arrive as float (sqrt(0.5) to ~6e-8 relative); world coordinates up to
    // ~11 then carry ~1e-6 absolute error at most.
    private const double TransformTolerance = 1e-6;

    [Fact]
    public void CubeWithExternalBinHasItsVerticesIndicesAndMaterial()
    {
        ImportedScene s = MeshFixtures.Import("cube.gltf");
        ImportedMesh cube = Assert.Single(s.Meshes);
        Assert.Equal(8, cube.VertexCount);
        Assert.Equal(12, cube.TriangleCount);
        Assert.Equal(new Double3(-0.5, -0.5, -0.5), cube.GetPosition(0));
        ImportedMaterial red = s.Materials[cube.MaterialIndex];
        Assert.Equal("red", red.Name);
        Assert.Equal(new Double3(0.8f, 0.2f, 0.1f), red.BaseColor);
        Assert.Equal(1, red.BaseAlpha);
        ImportedInstance instance = Assert.Single(s.Instances);
        Assert.Equal(new Double3(0.5, 0.5, 0.5), instance.WorldFromLocal.T);
        Assert.Equal("cube", instance.NodePath);
    }

    [Fact]
    public void TwoLevelHierarchyComposesTrsAndMatrixNodes()
    {
        ImportedScene s = MeshFixtures.Import("hierarchy.gltf");
        ImportedMesh tri = Assert.Single(s.Meshes);               // the LINES primitive is skipped…
        Assert.Equal(1, s.Stats.NonTrianglePrimitivesSkipped);    // …and counted
        Assert.True(tri.HasNormals);
        Assert.Equal(2, s.Instances.Count);

        // By hand: child p ↦ Rx(90°)p + (1,0,0); parent q ↦ 2·Ry(90°)q + (0,0,-5), with Ry(90°): x→−z, z→x.
        ImportedInstance child = s.Instances.Single(i => i.NodePath == "parent/child");
        AssertPoint(new Double3(0, 0, -7), child.WorldFromLocal.TransformPoint(new Double3(0, 0, 0)));
        AssertPoint(new Double3(0, 0, -9), child.WorldFromLocal.TransformPoint(new Double3(1, 0, 0)));
        AssertPoint(new Double3(2, 0, -7), child.WorldFromLocal.TransformPoint(new Double3(0, 1, 0)));

        // Matrix child (column-major x→y, y→−x, translation (3,0,0)) under the same parent.
        ImportedInstance matrix = s.Instances.Single(i => i.NodePath == "parent/matrixChild");
        AssertPoint(new Double3(0, 0, -11), matrix.WorldFromLocal.TransformPoint(new Double3(0, 0, 0)));
        AssertPoint(new Double3(0, 2, -11), matrix.WorldFromLocal.TransformPoint(new Double3(1, 0, 0)));
        AssertPoint(new Double3(0, 0, -9), matrix.WorldFromLocal.TransformPoint(new Double3(0, 1, 0)));
    }

    [Fact]
    public void TexturedQuadDecodesTheExternalPngAndReadsBothFactors()
    {
        ImportedScene s = MeshFixtures.Import("quad.gltf");   // data-URI buffer, external image
        AssertTexturedQuad(s);
    }

    [Fact]
    public void GlbWithTheImageInTheBinChunkReadsTheSame()
    {
        ImportedScene s = MeshFixtures.Import("quad.glb");
        AssertTexturedQuad(s);
        Assert.Contains("(embedded)", s.Materials[0].BaseColorTexture!.Source);
    }

    [Fact]
    public void DegenerateTrianglesAreSkippedAndCounted()
    {
        ImportedScene s = MeshFixtures.Import("degenerate.gltf");
        Assert.Equal(1, Assert.Single(s.Meshes).TriangleCount);
        Assert.Equal(2, s.Stats.DegenerateTrianglesSkipped);
    }

    [Fact]
    public void GltfAndObjCubesAreTheSameTrianglesInTheFileSpace()
    {
        var gltf = MeshFixtures.WorldTriangles(MeshFixtures.Import("cube.gltf"));
        var obj = MeshFixtures.WorldTriangles(MeshFixtures.Import("cube.obj"));
        Assert.Equal(12, gltf.Count);
        Assert.True(gltf.SetEquals(obj), "glTF: " + string.Join("; ", gltf.Order()) + "\nOBJ: " + string.Join("; ", obj.Order()));
    }

    [Fact]
    public void GltfGlbAndObjQuadsAgreeOnPositionsAndUvs()
    {
        ImportedMesh gltf = MeshFixtures.Import("quad.gltf").Meshes[0], glb = MeshFixtures.Import("quad.glb").Meshes[0];
        ImportedMesh obj = MeshFixtures.Import("quad.obj").Meshes[0];
        foreach (ImportedMesh m in new[] { glb, obj })
        {
            Assert.Equal(gltf.Positions.ToArray(), m.Positions.ToArray());
            Assert.Equal(gltf.Uvs.ToArray(), m.Uvs.ToArray());
            Assert.Equal(gltf.Indices.ToArray(), m.Indices.ToArray());
        }
    }

    private static void AssertTexturedQuad(ImportedScene s)
    {
        ImportedMesh quad = Assert.Single(s.Meshes);
        Assert.Equal((4, 2), (quad.VertexCount, quad.TriangleCount));
        Assert.False(quad.HasNormals);
        Assert.Equal(new float[] { 0, 1, 1, 1, 1, 0, 0, 0 }, quad.Uvs.ToArray());
        ImportedMaterial m = s.Materials[quad.MaterialIndex];
        Assert.Equal(Double3.One, m.BaseColor);
        Assert.Equal(new Double3(0.5, 0.25, 0), m.Emission);
        TextureOracle.AssertIsTex2x2(m.BaseColorTexture!.Image);
        Assert.Same(m.BaseColorTexture, m.EmissiveTexture);   // one image, decoded once
    }

    private static void AssertPoint(Double3 expected, Double3 actual) =>
        Assert.True((expected - actual).Length() < TransformTolerance, $"expected {expected}, got {actual}");
}
