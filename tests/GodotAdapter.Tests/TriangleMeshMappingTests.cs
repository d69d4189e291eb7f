using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.SceneHost.Godot;
using Xunit;
using static XPrimeRay.GodotAdapter.Tests.NodeTree;

namespace XPrimeRay.GodotAdapter.Tests;

/// <summary>ArrayMesh surfaces in the plain node model (what LiveSceneReader builds from SurfaceGetArrays) → MeshDesc/MeshInstanceDesc.</summary>
public class TriangleMeshMappingTests
{
    // A unit quad in z = 0 facing +Z, written clockwise as Godot's front faces are: (0,0) (0,1) (1,1) and (0,0) (1,1) (1,0).
    private static readonly float[] QuadPositions = [0, 0, 0, 0, 1, 0, 1, 1, 0, 1, 0, 0];
    private static readonly int[] QuadClockwise = [0, 1, 2, 0, 2, 3];

    private static GodotMeshSurface Quad(GodotResource? material = null) =>
        new(GodotMeshSurface.Triangles, QuadPositions, QuadClockwise, [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1], [0, 1, 0, 0, 1, 0, 1, 1], material);

    private static GodotResource ArrayMesh(string id, params GodotMeshSurface[] surfaces) =>
        new("ArrayMesh", Props((GodotMeshSurface.PropertyKey, surfaces.ToList())), id);

    private static SceneDescription Map(GodotNode root, out IReadOnlyList<string> warnings) => GodotSnapshotBuilder.DescribeGodotScene(root, out warnings);

    [Fact]
    public void OneMeshDescPerResourceSharedByEveryInstance()
    {
        GodotResource shared = ArrayMesh("quad", Quad());
        var root = Node("Main", "Node3D", children:
        [
            Mesh("A", shared, Affine3.Translation(new Double3(1, 0, 0))),
            Mesh("B", shared, Affine3.Translation(new Double3(0, 2, 0))),
            Mesh("C", ArrayMesh("other", Quad())),
        ]);
        SceneDescription d = Map(root, out var warnings);
        Assert.DoesNotContain(warnings, w => !w.Contains("no Camera3D")); // no camera on purpose
        Assert.Equal(2, d.Meshes.Count); // "quad" once for A and B, "other" once
        Assert.Equal(new[] { "objects/Main/A", "objects/Main/B", "objects/Main/C" }, d.MeshInstances.Select(i => i.Path));
        Assert.Equal(d.MeshInstances[0].MeshIndex, d.MeshInstances[1].MeshIndex);
        Assert.NotEqual(d.MeshInstances[0].MeshIndex, d.MeshInstances[2].MeshIndex);
        Assert.Equal(new Double3(0, 2, 0), d.MeshInstances[1].WorldFromLocal.T);
        Assert.Equal(2, d.Meshes[0].Mesh.TriangleCount);
    }

    [Fact]
    public void GodotClockwiseTrianglesBecomeCounterClockwiseWithTheSameFacing()
    {
        SceneDescription d = Map(Node("Main", "Node3D", children: Mesh("Q", ArrayMesh("q", Quad()))), out _);
        var mesh = d.Meshes.Single().Mesh;
        int[] ix = mesh.Indices.ToArray();
        for (int t = 0; t < 2; t++)
        {
            Double3 P(int v) => new(QuadPositions[3 * v], QuadPositions[3 * v + 1], QuadPositions[3 * v + 2]);
            var n = Double3.Cross(P(ix[3 * t + 1]) - P(ix[3 * t]), P(ix[3 * t + 2]) - P(ix[3 * t]));
            // Oracle: the authored normals say the quad faces +Z, so the counter-clockwise face normal must be +Z.
            Assert.True(n.Z > 0, $"triangle {t} faces {n.Z}");
        }
        Assert.Equal(8, mesh.Uvs.Length);
    }

    [Fact]
    public void SurfacesGetTheirOwnMaterialsAndPathsAndOverridesWin()
    {
        var red = Res("StandardMaterial3D", ("albedo_color", new GodotColor(1, 0, 0)));
        var blue = new GodotResource("StandardMaterial3D", Props(("albedo_color", new GodotColor(0, 0, 1))), "blue");
        var green = new GodotResource("StandardMaterial3D", Props(("albedo_color", new GodotColor(0, 1, 0))), "green");
        GodotResource mesh = ArrayMesh("two", Quad(red), Quad(blue));
        var root = Node("Main", "Node3D", children:
        [
            Mesh("Plain", mesh),
            Node("Overridden", "MeshInstance3D", props: Props(("mesh", mesh), ("surface_material_override/1", green))),
        ]);
        SceneDescription d = Map(root, out _);
        Assert.Equal(2, d.Meshes.Count); // two surfaces, shared by both nodes
        var byPath = d.MeshInstances.ToDictionary(i => i.Path);
        Assert.Equal(new[] { "objects/Main/Overridden/0", "objects/Main/Overridden/1", "objects/Main/Plain/0", "objects/Main/Plain/1" }, byPath.Keys.Order());
        Double3 Color(string p) => d.Materials[byPath[p].MaterialIndex].BaseColor;
        Assert.Equal(new Double3(1, 0, 0), Color("objects/Main/Plain/0"));
        Assert.Equal(new Double3(0, 0, 1), Color("objects/Main/Plain/1"));
        Assert.Equal(new Double3(1, 0, 0), Color("objects/Main/Overridden/0"));
        Assert.Equal(new Double3(0, 1, 0), Color("objects/Main/Overridden/1"));
    }

    [Fact]
    public void NonTriangleAndDegenerateSurfacesAreReported()
    {
        var lines = new GodotMeshSurface(1, QuadPositions, [0, 1], [], [], null);
        var flat = new GodotMeshSurface(GodotMeshSurface.Triangles, [0, 0, 0, 1, 1, 1, 2, 2, 2], [], [], [], null); // collinear
        SceneDescription d = Map(Node("Main", "Node3D", children: Mesh("M", ArrayMesh("m", lines, flat, Quad()))), out var warnings);
        Assert.Single(d.Meshes);
        Assert.Contains(warnings, w => w.Contains("surface 0") && w.Contains("primitive type 1"));
        Assert.Contains(warnings, w => w.Contains("surface 1") && w.Contains("degenerate"));
    }

    [Fact]
    public void MeshInstancesBuildIntoTheSnapshotAndAreHitWhereTheQuadIs()
    {
        var root = Node("Main", "Node3D", children: Mesh("Q", ArrayMesh("q", Quad()), Affine3.Translation(new Double3(-0.5, -0.5, -3))));
        SceneSnapshot snapshot = GodotSnapshotBuilder.BuildFromGodotScene(root, out _);
        Assert.Contains("objects/Main/Q", snapshot.Geometry.Paths);
        var provider = new XPrimeRay.RendererCore.Geometry.BVHGeometryQueryProvider(snapshot);
        var seg = new XPrimeRay.RendererCore.Transport.RaySeg { A = new Double3(0.1, 0.2, 0), B = new Double3(0.1, 0.2, -6) };
        Assert.True(provider.ClosestHit(seg, out var hit, out _));
        // Oracle: the quad lies in z = −3, so the chord parameter is 3/6.
        Assert.Equal(0.5, hit.T, 9);
        Assert.Equal(-3, hit.Position.Z, 9);
    }
}
