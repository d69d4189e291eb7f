using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Meshes;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Meshes;

public class ObjImporterTests
{
    [Fact]
    public void CubeHasEightVerticesTwelveTrianglesAndItsMtlColours()
    {
        ImportedScene s = MeshFixtures.Import("cube.obj");
        ImportedMesh cube = Assert.Single(s.Meshes);
        Assert.Equal("cube", cube.Name);
        Assert.Equal(8, cube.VertexCount);                     // each v used with no vt/vn: one vertex per v
        Assert.Equal(12, cube.TriangleCount);                  // six quads, two fan triangles each
        Assert.Equal(6, s.Stats.PolygonsTriangulated);
        Assert.False(cube.HasNormals);                          // none in the file, none generated
        Assert.False(cube.HasUvs);
        ImportedMaterial red = s.Materials[cube.MaterialIndex];
        Assert.Equal("red", red.Name);
        // Kd 0.8 0.2 0.1 parsed to float, widened to double: equal to the float literals exactly.
        Assert.Equal(new Double3(0.8f, 0.2f, 0.1f), red.BaseColor);
        Assert.Equal(Double3.Zero, red.Emission);
        Assert.Null(red.BaseColorTexture);
        ImportedInstance instance = Assert.Single(s.Instances);
        Assert.Equal(Affine3.Identity.T, instance.WorldFromLocal.T);
        Assert.True(s.Stats.StatementsIgnored >= 5, "s, Ns, Ka, Ks, illum are counted, not fatal");
    }

    [Fact]
    public void PentagonIsAFanOfThreeAndNegativeIndicesCountBack()
    {
        ImportedScene s = MeshFixtures.Import("polygons.obj");
        Assert.Equal(2, s.Meshes.Count);
        ImportedMesh pentagon = s.Meshes.Single(m => m.Name == "pentagon");
        Assert.Equal(3, pentagon.TriangleCount);
        // Fan from the first corner: (1,2,3), (1,3,4), (1,4,5) in file order, 0-based here.
        Assert.Equal(new[] { 0, 1, 2, 0, 2, 3, 0, 3, 4 }, pentagon.Indices.ToArray());
        Assert.Equal(new Double3(-1, 1, 0), pentagon.GetPosition(4));

        ImportedMesh tail = s.Meshes.Single(m => m.Name == "tail");
        // -3, -2, -1 after eight v lines are vertices 6, 7, 8 (1-based): (10,0,0), (11,0,0), (10,1,0).
        (Double3 a, Double3 b, Double3 c) = tail.GetTriangle(0);
        Assert.Equal((new Double3(10, 0, 0), new Double3(11, 0, 0), new Double3(10, 1, 0)), (a, b, c));
        Assert.Equal(new float[] { 0, 0, 1, 0, 0, 1, 0, 0, 1 }, tail.Normals.ToArray());
        Assert.Equal(1, s.Stats.PolygonsTriangulated);
        Assert.Equal(1, s.Stats.LinesAndPointsSkipped);
    }

    [Fact]
    public void QuadKeepsNormalsFlipsVAndDecodesItsTextures()
    {
        ImportedScene s = MeshFixtures.Import("quad.obj");
        ImportedMesh quad = Assert.Single(s.Meshes);
        Assert.Equal(4, quad.VertexCount);
        Assert.Equal(2, quad.TriangleCount);
        Assert.True(quad.HasNormals);
        // vt (0,0) is OBJ's bottom-left, which is (0,1) with v measured down from the top row.
        Assert.Equal(new float[] { 0, 1, 1, 1, 1, 0, 0, 0 }, quad.Uvs.ToArray());
        ImportedMaterial m = s.Materials[quad.MaterialIndex];
        Assert.Equal(new Double3(0.5f, 0.25f, 0), m.Emission);
        Assert.NotNull(m.BaseColorTexture);
        // map_Kd with a "-s 1 1 1" option and map_Ke name the same file: decoded once, shared.
        Assert.Same(m.BaseColorTexture, m.EmissiveTexture);
        TextureOracle.AssertIsTex2x2(m.BaseColorTexture!.Image);
    }

    [Fact]
    public void DegenerateTrianglesAreSkippedAndCounted()
    {
        ImportedScene s = MeshFixtures.Import("degenerate.obj");
        ImportedMesh m = Assert.Single(s.Meshes);
        Assert.Equal(1, m.TriangleCount);
        Assert.Equal(2, s.Stats.DegenerateTrianglesSkipped);   // the collinear one and the repeated corner
        Assert.Equal(1, s.Stats.Triangles);
    }
}
