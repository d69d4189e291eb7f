using System.Collections.Generic;
using SharpGLTF.Schema2;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// Flattens the default scene's node tree into (node, world transform, name path), parents composed in double. The walk
/// runs on node indices, so SharpGLTF's model and <see cref="GltfFastReader"/>'s JSON give the same result.
/// </summary>
internal static class GltfNodes
{
    /// <summary>The nodes of a SharpGLTF model (see <see cref="Flatten(IEnumerable{int}, IReadOnlyList{int[]}, IReadOnlyList{string?}, IReadOnlyList{Affine3})"/>).</summary>
    public static List<(int Node, Affine3 World, string Path)> Flatten(ModelRoot model)
    {
        IReadOnlyList<Node> nodes = model.LogicalNodes;
        int[][] children = new int[nodes.Count][];
        string?[] names = new string?[nodes.Count];
        var locals = new Affine3[nodes.Count];
        for (int i = 0; i < nodes.Count; i++)
        {
            var kids = new List<int>();
            foreach (Node child in nodes[i].VisualChildren) kids.Add(child.LogicalIndex);
            children[i] = kids.ToArray();
            names[i] = nodes[i].Name;
            locals[i] = Local(nodes[i]);
        }
        Scene? scene = model.DefaultScene ?? (model.LogicalScenes.Count > 0 ? model.LogicalScenes[0] : null);
        var roots = new List<int>();
        if (scene is not null)
            foreach (Node root in scene.VisualChildren) roots.Add(root.LogicalIndex);
        else
            roots.AddRange(RootsWithoutScene(children));
        return Flatten(roots, children, names, locals);
    }

    /// <summary>
    /// Every node reachable from <paramref name="roots"/>, ordered by node index, with its world transform and its path
    /// of names from the root ('/'-separated; unnamed nodes as <c>node&lt;index&gt;</c>).
    /// </summary>
    public static List<(int Node, Affine3 World, string Path)> Flatten(IEnumerable<int> roots, IReadOnlyList<int[]> children,
        IReadOnlyList<string?> names, IReadOnlyList<Affine3> locals)
    {
        var result = new List<(int, Affine3, string)>();
        var stack = new Stack<(int Node, Affine3 Parent, string ParentPath)>();
        var seen = new HashSet<int>();
        foreach (int root in roots) stack.Push((root, Affine3.Identity, ""));
        while (stack.Count > 0)
        {
            (int node, Affine3 parent, string parentPath) = stack.Pop();
            if (!seen.Add(node)) continue; // a node appears once in a valid tree; never loop on a broken one
            Affine3 world = parent.Compose(locals[node]);
            string name = string.IsNullOrEmpty(names[node]) ? $"node{node}" : names[node]!;
            string path = parentPath.Length == 0 ? name : parentPath + "/" + name;
            result.Add((node, world, path));
            foreach (int child in children[node]) stack.Push((child, world, path));
        }
        result.Sort((a, b) => a.Item1.CompareTo(b.Item1));
        return result;
    }

    /// <summary>A scene-less file: every node that is nobody's child is a root (the glTF spec leaves this to the application).</summary>
    public static IEnumerable<int> RootsWithoutScene(IReadOnlyList<int[]> children)
    {
        bool[] isChild = new bool[children.Count];
        foreach (int[] kids in children)
            foreach (int k in kids) isChild[k] = true;
        for (int i = 0; i < children.Count; i++)
            if (!isChild[i]) yield return i;
    }

    /// <summary>
    /// The node's local transform in double: a matrix as written, or T·R·S composed here from the float
    /// components (glTF 2.0 §3.5.3).
    /// </summary>
    internal static Affine3 Local(Node node)
    {
        SharpGLTF.Transforms.AffineTransform t = node.LocalTransform;
        if (t.IsMatrix) return FromMatrix(t.Matrix);
        System.Numerics.Quaternion q = t.Rotation;
        System.Numerics.Vector3 s = t.Scale, p = t.Translation;
        return Trs(new Double3(p.X, p.Y, p.Z), q.X, q.Y, q.Z, q.W, new Double3(s.X, s.Y, s.Z));
    }

    /// <summary>
    /// A node matrix as System.Numerics holds it: row-vector, so the glTF file's column-major 16 numbers fill M11, M12, …
    /// in order and the translation is M41..M43; Affine3's row i, column j is the matrix's element (j, i).
    /// </summary>
    internal static Affine3 FromMatrix(System.Numerics.Matrix4x4 m) =>
        new(m.M11, m.M21, m.M31, m.M12, m.M22, m.M32, m.M13, m.M23, m.M33, new Double3(m.M41, m.M42, m.M43));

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
