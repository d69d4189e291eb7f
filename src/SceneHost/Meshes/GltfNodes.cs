using System.Collections.Generic;
using SharpGLTF.Schema2;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>Flattens the default scene's node tree into (node, world transform, name path), parents composed in double.</summary>
internal static class GltfNodes
{
    public static List<(Node Node, Affine3 World, string Path)> Flatten(ModelRoot model)
    {
        var result = new List<(Node, Affine3, string)>();
        Scene? scene = model.DefaultScene ?? (model.LogicalScenes.Count > 0 ? model.LogicalScenes[0] : null);
        IEnumerable<Node> roots = scene is not null ? scene.VisualChildren : RootsWithoutScene(model);
        var stack = new Stack<(Node Node, Affine3 Parent, string ParentPath)>();
        var seen = new HashSet<int>();
        foreach (Node root in roots) stack.Push((root, Affine3.Identity, ""));
        while (stack.Count > 0)
        {
            (Node node, Affine3 parent, string parentPath) = stack.Pop();
            if (!seen.Add(node.LogicalIndex)) continue; // a node appears once in a valid tree; never loop on a broken one
            Affine3 world = parent.Compose(Local(node));
            string name = string.IsNullOrEmpty(node.Name) ? $"node{node.LogicalIndex}" : node.Name;
            string path = parentPath.Length == 0 ? name : parentPath + "/" + name;
            result.Add((node, world, path));
            foreach (Node child in node.VisualChildren) stack.Push((child, world, path));
        }
        result.Sort((a, b) => a.Item1.LogicalIndex.CompareTo(b.Item1.LogicalIndex));
        return result;
    }

    /// <summary>A scene-less file: every node without a parent is a root (the glTF spec leaves this to the application).</summary>
    private static IEnumerable<Node> RootsWithoutScene(ModelRoot model)
    {
        foreach (Node n in model.LogicalNodes)
            if (n.VisualParent is null) yield return n;
    }

    /// <summary>
    /// The node's local transform in double: a matrix as written, or T·R·S composed here from the float
    /// components (glTF 2.0 §3.5.3). System.Numerics matrices are row-vector (translation in M41..M43), so
    /// Affine3's row i, column j is the matrix's element (j, i).
    /// </summary>
    internal static Affine3 Local(Node node)
    {
        SharpGLTF.Transforms.AffineTransform t = node.LocalTransform;
        if (t.IsMatrix)
        {
            System.Numerics.Matrix4x4 m = t.Matrix;
            return new Affine3(m.M11, m.M21, m.M31, m.M12, m.M22, m.M32, m.M13, m.M23, m.M33, new Double3(m.M41, m.M42, m.M43));
        }
        System.Numerics.Quaternion q = t.Rotation;
        System.Numerics.Vector3 s = t.Scale, p = t.Translation;
        return Trs(new Double3(p.X, p.Y, p.Z), q.X, q.Y, q.Z, q.W, new Double3(s.X, s.Y, s.Z));
    }

    /// <summary>Translation · Rotation(unit quaternion x, y, z, w; renormalised in double) · Scale.</summary>
    internal static Affine3 Trs(Double3 translation, double x, double y, double z, double w, Double3 scale)
    {
        double norm = System.Math.Sqrt(x * x + y * y + z * z + w * w);
        if (norm > 0) { x /= norm; y /= norm; z /= norm; w /= norm; } else { w = 1; }
        var c0 = new Double3(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w));
        var c1 = new Double3(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w));
        var c2 = new Double3(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y));
        return Affine3.FromColumns(c0 * scale.X, c1 * scale.Y, c2 * scale.Z, translation);
    }
}
