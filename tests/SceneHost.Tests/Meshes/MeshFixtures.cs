using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Meshes;
using XPrimeRay.SceneHost.Tests.SceneFile;

namespace XPrimeRay.SceneHost.Tests.Meshes;

/// <summary>The committed files under tests/SceneHost.Tests/Fixtures/Meshes (made by hand or by its make_fixtures.py).</summary>
internal static class MeshFixtures
{
    public static string Path(string name) => SceneFileTestSupport.RepositoryFile("tests/SceneHost.Tests/Fixtures/Meshes/" + name);

    public static ImportedScene Import(string name) => MeshImporter.Import(Path(name));

    /// <summary>
    /// Every instance's triangles in the file's space, each as its corners rotated so the smallest comes first
    /// (winding kept), rounded to 1e-9 so exact-in-float values compare as set members.
    /// </summary>
    public static HashSet<string> WorldTriangles(ImportedScene scene)
    {
        var set = new HashSet<string>();
        foreach (ImportedInstance instance in scene.Instances)
        {
            ImportedMesh mesh = scene.Meshes[instance.MeshIndex];
            for (int t = 0; t < mesh.TriangleCount; t++)
            {
                (Double3 a, Double3 b, Double3 c) = mesh.GetTriangle(t);
                string[] corners = [Key(instance.WorldFromLocal.TransformPoint(a)), Key(instance.WorldFromLocal.TransformPoint(b)),
                    Key(instance.WorldFromLocal.TransformPoint(c))];
                int first = Array.IndexOf(corners, corners.Min(StringComparer.Ordinal));
                set.Add(string.Join(" | ", Enumerable.Range(0, 3).Select(k => corners[(first + k) % 3])));
            }
        }
        return set;
    }

    private static string Key(Double3 p) => FormattableString.Invariant($"({Math.Round(p.X, 9)}, {Math.Round(p.Y, 9)}, {Math.Round(p.Z, 9)})");
}
