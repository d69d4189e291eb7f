using System;
using System.Linq;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel;

public class AabbBvhBuildTests
{
    private static bool Encloses(Aabb3 outer, Aabb3 inner) =>
        outer.Min.X <= inner.Min.X && outer.Min.Y <= inner.Min.Y && outer.Min.Z <= inner.Min.Z &&
        outer.Max.X >= inner.Max.X && outer.Max.Y >= inner.Max.Y && outer.Max.Z >= inner.Max.Z;

    /// <summary>
    /// Walks the tree independently of the traversal code and checks the structural contract:
    /// children enclosed by parents, leaves ≤ MaxLeafSize in ascending index order, every finite
    /// non-empty item in exactly one leaf, unbounded items exactly in the side list; returns the depth.
    /// </summary>
    private static int CheckStructure(AabbBvh bvh, Aabb3[] boxes)
    {
        int[] seen = new int[boxes.Length];
        int maxDepth = 0;
        if (bvh.Nodes.Length > 0)
        {
            BvhNode[] nodes = bvh.Nodes.ToArray();
            int[] order = bvh.ItemOrder.ToArray();
            var stack = new System.Collections.Generic.Stack<(int Node, int Depth)>();
            stack.Push((0, 0));
            int visitedNodes = 0;
            while (stack.Count > 0)
            {
                (int index, int depth) = stack.Pop();
                visitedNodes++;
                maxDepth = Math.Max(maxDepth, depth);
                BvhNode node = nodes[index];
                if (node.IsLeaf)
                {
                    Assert.True(node.Count <= AabbBvh.MaxLeafSize);
                    for (int s = node.LeftOrFirst; s < node.LeftOrFirst + node.Count; s++)
                    {
                        int item = order[s];
                        seen[item]++;
                        Assert.True(Encloses(node.Bounds, boxes[item]));
                        if (s > node.LeftOrFirst) Assert.True(order[s - 1] < item);
                    }
                }
                else
                {
                    Assert.True(Encloses(node.Bounds, nodes[node.LeftOrFirst].Bounds));
                    Assert.True(Encloses(node.Bounds, nodes[node.LeftOrFirst + 1].Bounds));
                    stack.Push((node.LeftOrFirst + 1, depth + 1));
                    stack.Push((node.LeftOrFirst, depth + 1));
                }
            }
            Assert.Equal(nodes.Length, visitedNodes); // no orphan nodes
        }
        int[] unbounded = bvh.UnboundedItems.ToArray();
        Assert.Equal(unbounded.OrderBy(i => i), unbounded);
        foreach (int u in unbounded) seen[u]++;
        for (int i = 0; i < boxes.Length; i++)
        {
            Aabb3 b = AabbBvh.Sanitize(boxes[i]);
            bool finite = b.Min.IsFinite() && b.Max.IsFinite();
            Assert.Equal(b.IsEmpty ? 0 : 1, seen[i]);
            Assert.Equal(!b.IsEmpty && !finite, unbounded.Contains(i));
        }
        Assert.Equal(maxDepth, bvh.Depth);
        return maxDepth;
    }

    [Theory]
    [InlineData(1, 0)]
    [InlineData(2, 1)]
    [InlineData(3, 9)]
    [InlineData(4, 64)]
    [InlineData(5, 1500)]
    public void StructureIsConsistent(int seed, int count)
    {
        Aabb3[] boxes = BvhTestData.MixedBoxes(new Random(seed), count);
        int depth = CheckStructure(AabbBvh.Build(boxes), boxes);
        Assert.True(depth <= AabbBvh.MaxDepth);
    }

    [Fact]
    public void BuildIsDeterministic()
    {
        Aabb3[] boxes = BvhTestData.MixedBoxes(new Random(21), 2000);
        AabbBvh a = AabbBvh.Build(boxes), b = AabbBvh.Build(boxes.ToArray());
        Assert.Equal(a.ItemOrder.ToArray(), b.ItemOrder.ToArray());
        Assert.Equal(a.UnboundedItems.ToArray(), b.UnboundedItems.ToArray());
        Assert.Equal(a.Nodes.Length, b.Nodes.Length);
        for (int i = 0; i < a.Nodes.Length; i++)
        {
            BvhNode x = a.Nodes[i], y = b.Nodes[i];
            Assert.True(x.LeftOrFirst == y.LeftOrFirst && x.Count == y.Count &&
                        x.Bounds.Min == y.Bounds.Min && x.Bounds.Max == y.Bounds.Max, $"node {i} differs");
        }
    }

    public static TheoryData<string> Adversarial() => new() { "identical", "line", "exponential", "exponential-flat" };

    private static Aabb3[] AdversarialBoxes(string name) => name switch
    {
        "identical" => Enumerable.Repeat(new Aabb3(new Double3(1, 2, 3), new Double3(2, 3, 4)), 10_000).ToArray(),
        "line" => Enumerable.Range(0, 10_000).Select(i => new Aabb3(new Double3(i, 0, 0), new Double3(i + 0.5, 0.5, 0.5))).ToArray(),
        // Centroids at 2^i: one equal-width bin swallows all but a handful, so pure binned SAH would
        // peel a few items per level and reach depth ~200.
        "exponential" => Enumerable.Range(0, 1000).Select(i => { double x = Math.Pow(2, i); return new Aabb3(new Double3(x, 0, 0), new Double3(x * 1.001, 1, 1)); }).ToArray(),
        "exponential-flat" => Enumerable.Range(0, 1000).Select(i => { var p = new Double3(Math.Pow(2, i), 0, 0); return new Aabb3(p, p); }).ToArray(),
        _ => throw new ArgumentException(name),
    };

    [Theory]
    [MemberData(nameof(Adversarial))]
    public void DepthStaysWithinBoundForAdversarialInputs(string name)
    {
        Aabb3[] boxes = AdversarialBoxes(name);
        var bvh = AabbBvh.Build(boxes);
        int depth = CheckStructure(bvh, boxes);
        Assert.True(depth <= AabbBvh.MaxDepth, $"depth {depth}");

        // Queries stay exact on these trees too.
        var rng = new Random(5);
        int[] buf = new int[boxes.Length];
        for (int q = 0; q < 20; q++)
        {
            Aabb3 target = boxes[rng.Next(boxes.Length)];
            Double3 p = target.Center;
            int n = bvh.CollectPoint(p, buf);
            Assert.Equal(BvhTestData.BruteForcePoint(boxes, p), buf.Take(n).OrderBy(i => i));
        }
    }

    [Fact]
    public void ExponentialInputActuallyHitsTheDepthFallback()
    {
        // Keeps the adversarial test honest: a balanced tree over 1000 items has depth 8, so a depth far
        // above that shows the SAH went lopsided and the median fallback is what held the bound.
        var bvh = AabbBvh.Build(AdversarialBoxes("exponential-flat"));
        Assert.True(bvh.Depth > 30, $"depth {bvh.Depth}");
    }

    [Fact]
    public void LevelsToLeafMatchesHalving()
    {
        Assert.Equal(0, AabbBvhBuilder.LevelsToLeaf(4));
        Assert.Equal(1, AabbBvhBuilder.LevelsToLeaf(5));
        Assert.Equal(1, AabbBvhBuilder.LevelsToLeaf(8));
        Assert.Equal(2, AabbBvhBuilder.LevelsToLeaf(9));
        Assert.Equal(12, AabbBvhBuilder.LevelsToLeaf(10_000)); // ⌈log2(10000/4)⌉ = 12
    }
}
