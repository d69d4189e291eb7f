using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// Universes (numbered 0 … <see cref="UniverseCount"/> − 1, each a flat space with its own scene) joined by wormholes whose
/// mouths are balls placed in them (charter §15.3, as a graph: a wormhole may join two places of one universe, and loops are
/// allowed; rays end by their crossing budget instead). Each universe keeps a BVH over its mouths' bounding boxes, so a ray
/// pays one tree query per straight run, and nothing per mouth it does not approach.
/// </summary>
public sealed class WormholeSceneGraph<TProfile> where TProfile : struct, IWormholeProfile
{
    private readonly WormholeChart<TProfile>[] _wormholes;
    private readonly AabbBvh[] _trees;
    /// <summary>Per universe: tree item → mouth id (2·wormhole for mouth A, 2·wormhole + 1 for B).</summary>
    private readonly int[][] _mouthIds;

    /// <exception cref="ArgumentException">A mouth names a universe outside [0, universeCount), or two mouth balls in one universe overlap (the ray would be in two charts at once).</exception>
    public WormholeSceneGraph(int universeCount, IReadOnlyList<WormholeChart<TProfile>> wormholes)
    {
        if (universeCount < 1) throw new ArgumentException($"a wormhole scene needs at least one universe (got {universeCount})", nameof(universeCount));
        UniverseCount = universeCount;
        _wormholes = [.. wormholes];
        var boxes = new List<Aabb3>[universeCount];
        var ids = new List<int>[universeCount];
        for (int u = 0; u < universeCount; u++) { boxes[u] = []; ids[u] = []; }
        for (int w = 0; w < _wormholes.Length; w++)
            for (int m = 0; m < 2; m++)
            {
                int side = m == 0 ? 1 : -1;
                MouthPlacement mouth = _wormholes[w].Mouth(side);
                if (mouth.Universe >= universeCount)
                    throw new ArgumentException($"wormhole {w} mouth {(m == 0 ? "A" : "B")} is in universe {mouth.Universe}, but there are only {universeCount} (0 … {universeCount - 1})", nameof(wormholes));
                double radius = _wormholes[w].WorldRadius(side);
                foreach (int other in ids[mouth.Universe])
                {
                    MouthPlacement o = MouthOf(other, out double otherRadius);
                    if (Double3.Distance(o.Centre, mouth.Centre) < radius + otherRadius)
                        throw new ArgumentException($"wormhole {w} mouth {(m == 0 ? "A" : "B")} overlaps wormhole {other / 2} mouth {(other % 2 == 0 ? "A" : "B")} in universe {mouth.Universe}: " +
                            $"centres {Double3.Distance(o.Centre, mouth.Centre):R} apart, radii {radius:R} and {otherRadius:R}; move them apart or make them smaller", nameof(wormholes));
                }
                var extent = new Double3(radius, radius, radius);
                boxes[mouth.Universe].Add(new Aabb3(mouth.Centre - extent, mouth.Centre + extent));
                ids[mouth.Universe].Add(2 * w + m);
            }
        _trees = new AabbBvh[universeCount];
        _mouthIds = new int[universeCount][];
        for (int u = 0; u < universeCount; u++)
        {
            _trees[u] = AabbBvh.Build(boxes[u].ToArray());
            _mouthIds[u] = [.. ids[u]];
        }
    }

    public int UniverseCount { get; }
    public ReadOnlySpan<WormholeChart<TProfile>> Wormholes => _wormholes;
    public ref readonly WormholeChart<TProfile> Wormhole(int index) => ref _wormholes[index];

    /// <summary>Number of mouths in <paramref name="universe"/>.</summary>
    public int MouthCount(int universe) => _mouthIds[universe].Length;

    /// <summary>The largest distance of a mouth ball's far edge from the universe's origin (0 without mouths).</summary>
    public double Extent(int universe)
    {
        double extent = 0;
        foreach (int id in _mouthIds[universe])
        {
            MouthPlacement m = MouthOf(id, out double radius);
            extent = Math.Max(extent, m.Centre.Length() + radius);
        }
        return extent;
    }

    private MouthPlacement MouthOf(int id, out double radius)
    {
        int side = id % 2 == 0 ? 1 : -1;
        radius = _wormholes[id / 2].WorldRadius(side);
        return _wormholes[id / 2].Mouth(side);
    }

    /// <summary>
    /// The first mouth ball the straight ray p + t·d (unit d, 0 ≤ t ≤ <paramref name="maxDistance"/>) enters in
    /// <paramref name="universe"/>: its wormhole, side and t. A ray already inside a ball counts as entering it at t = 0
    /// only while it moves inward (one that has just left a ball, inside it by rounding, is not sent back).
    /// </summary>
    public bool FirstEntry(int universe, Double3 p, Double3 d, double maxDistance, out int wormhole, out int side, out double t)
    {
        var visitor = new EntryVisitor(this, universe, p, d);
        _trees[universe].QuerySegment(p, p + d * maxDistance, 0, ref visitor);
        wormhole = visitor.Best / 2;
        side = visitor.Best % 2 == 0 ? 1 : -1;
        t = visitor.BestT;
        return visitor.Best >= 0 && t <= maxDistance;
    }

    /// <summary>The mouth ball of <paramref name="universe"/> that contains p (a camera inside a mouth), if any: one point query of the mouth BVH.</summary>
    public bool Containing(int universe, Double3 p, out int wormhole, out int side)
    {
        var visitor = new ContainingVisitor(this, universe, p);
        _trees[universe].QueryPoint(p, ref visitor);
        wormhole = visitor.Found / 2;
        side = visitor.Found % 2 == 0 ? 1 : -1;
        if (visitor.Found < 0) { wormhole = -1; side = 1; }
        return visitor.Found >= 0;
    }

    private struct ContainingVisitor(WormholeSceneGraph<TProfile> graph, int universe, Double3 p) : IBvhVisitor
    {
        public int Found = -1;

        public bool Visit(int itemIndex)
        {
            int id = graph._mouthIds[universe][itemIndex];
            MouthPlacement m = graph.MouthOf(id, out double radius);
            if ((p - m.Centre).LengthSquared() >= radius * radius) return true;
            Found = id;
            return false;
        }
    }

    /// <summary>Universes a ray starting in <paramref name="universe"/> can reach through any number of throats (itself included), ascending.</summary>
    public IReadOnlyList<int> ReachableFrom(int universe)
    {
        bool[] seen = new bool[UniverseCount];
        var stack = new Stack<int>();
        stack.Push(universe);
        seen[universe] = true;
        while (stack.Count > 0)
        {
            int u = stack.Pop();
            foreach (WormholeChart<TProfile> w in _wormholes)
            {
                int next = w.A.Universe == u ? w.B.Universe : w.B.Universe == u ? w.A.Universe : -1;
                if (next >= 0 && !seen[next]) { seen[next] = true; stack.Push(next); }
            }
        }
        var list = new List<int>();
        for (int u = 0; u < UniverseCount; u++) if (seen[u]) list.Add(u);
        return list;
    }

    /// <summary>True when some ray can pass throats and come back to where it started: a wormhole joining a universe to itself, or a loop of universes.</summary>
    public bool HasCycles
    {
        get
        {
            // A graph on U vertices with a loop edge or with more edges than a forest allows has a cycle; union–find counts that.
            int[] parent = new int[UniverseCount];
            for (int u = 0; u < UniverseCount; u++) parent[u] = u;
            int Find(int u) { while (parent[u] != u) u = parent[u] = parent[parent[u]]; return u; }
            foreach (WormholeChart<TProfile> w in _wormholes)
            {
                int a = Find(w.A.Universe), b = Find(w.B.Universe);
                if (a == b) return true;
                parent[a] = b;
            }
            return false;
        }
    }

    private struct EntryVisitor(WormholeSceneGraph<TProfile> graph, int universe, Double3 p, Double3 d) : IBvhVisitor
    {
        public int Best = -1;
        public double BestT = double.PositiveInfinity;

        public bool Visit(int itemIndex)
        {
            int id = graph._mouthIds[universe][itemIndex];
            MouthPlacement m = graph.MouthOf(id, out double radius);
            Double3 q = p - m.Centre;
            double pd = Double3.Dot(q, d), c = q.LengthSquared() - radius * radius, disc = pd * pd - c;
            if (!(disc > 0)) return true;
            double root = Math.Sqrt(disc), enter = -pd - root;
            double t = enter >= 0 ? enter : (c < 0 && pd < 0 ? 0 : double.PositiveInfinity);
            if (t < BestT) { BestT = t; Best = id; }
            return true;
        }
    }
}
