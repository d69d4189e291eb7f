using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity.Wormholes;

/// <summary><see cref="WormholeSceneGraph{TProfile}"/>: the per-universe mouth BVH against brute force, and graph validation.</summary>
public class WormholeSceneGraphTests
{
    private static WormholeChart<CompactFlareProfile> Wormhole(MouthPlacement a, MouthPlacement b) => new(AtlasTestKit.Flare, double.NaN, a, b);

    [Fact]
    public void FirstEntryMatchesBruteForceOverEveryMouth()
    {
        // 3 universes, 12 mouths of random scales at random non-overlapping places.
        var rng = new Random(5);
        var placed = new List<MouthPlacement>();
        var charts = new List<WormholeChart<CompactFlareProfile>>();
        MouthPlacement Place()
        {
            while (true)
            {
                var m = MouthPlacement.At(rng.Next(3), new Double3(rng.NextDouble() * 40 - 20, rng.NextDouble() * 40 - 20, rng.NextDouble() * 40 - 20), 0.5 + rng.NextDouble() * 2);
                bool clear = true;
                foreach (MouthPlacement o in placed)
                    clear &= o.Universe != m.Universe || Double3.Distance(o.Centre, m.Centre) > 1.75 * (o.Scale + m.Scale);
                if (clear) { placed.Add(m); return m; }
            }
        }
        for (int w = 0; w < 6; w++) charts.Add(Wormhole(Place(), Place()));
        var graph = new WormholeSceneGraph<CompactFlareProfile>(3, charts);
        int hits = 0;
        for (int i = 0; i < 3000; i++)
        {
            int universe = rng.Next(3);
            var p = new Double3(rng.NextDouble() * 60 - 30, rng.NextDouble() * 60 - 30, rng.NextDouble() * 60 - 30);
            if (graph.Containing(universe, p, out _, out _)) continue;
            var d = new Double3(rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5).Normalized();
            // Half the rays aim near a mouth of their universe (random directions alone rarely meet a ball), so both hits
            // and near misses are tested.
            if (i % 2 == 0 && placed.Find(m => m.Universe == universe) is { Scale: > 0 } aim)
                d = (aim.Centre + d * (4 * aim.Scale) - p).Normalized();
            // Brute force: the smallest positive entry root over every mouth of the universe.
            double best = double.PositiveInfinity;
            for (int w = 0; w < charts.Count; w++)
                for (int side = 1; side >= -1; side -= 2)
                {
                    MouthPlacement m = charts[w].Mouth(side);
                    if (m.Universe != universe) continue;
                    double radius = charts[w].WorldRadius(side);
                    Double3 q = p - m.Centre;
                    double pd = Double3.Dot(q, d), disc = pd * pd - (q.LengthSquared() - radius * radius);
                    if (disc > 0 && -pd - Math.Sqrt(disc) > 0) best = Math.Min(best, -pd - Math.Sqrt(disc));
                }
            bool found = graph.FirstEntry(universe, p, d, 1e3, out int wormhole, out int s, out double t);
            Assert.Equal(double.IsFinite(best), found);
            if (!found) continue;
            hits++;
            Assert.Equal(best, t);
            Assert.Equal(universe, charts[wormhole].Mouth(s).Universe);
        }
        Assert.True(hits > 100, $"only {hits} rays met a mouth");
    }

    [Fact]
    public void OverlappingMouthsInOneUniverseAreAnError()
    {
        var e = Assert.Throws<ArgumentException>(() => new WormholeSceneGraph<CompactFlareProfile>(1,
            [Wormhole(MouthPlacement.At(0, default), MouthPlacement.At(0, new Double3(3, 0, 0)))]));
        Assert.Contains("overlaps", e.Message);
        // The same two places in two universes are fine.
        _ = new WormholeSceneGraph<CompactFlareProfile>(2, [Wormhole(MouthPlacement.At(0, default), MouthPlacement.At(1, default))]);
    }

    [Fact]
    public void MouthInAMissingUniverseIsAnError()
    {
        var e = Assert.Throws<ArgumentException>(() => new WormholeSceneGraph<CompactFlareProfile>(2,
            [Wormhole(MouthPlacement.At(0, default), MouthPlacement.At(2, default))]));
        Assert.Contains("universe 2", e.Message);
    }

    [Fact]
    public void CyclesAndReachabilityFollowTheWormholes()
    {
        // 0 — 1 — 2 is a tree; adding 2 — 0 closes a loop; universe 3 has no mouth.
        var chain = new List<WormholeChart<CompactFlareProfile>>
        {
            Wormhole(MouthPlacement.At(0, default), MouthPlacement.At(1, default)),
            Wormhole(MouthPlacement.At(1, new Double3(10, 0, 0)), MouthPlacement.At(2, default)),
        };
        var tree = new WormholeSceneGraph<CompactFlareProfile>(4, chain);
        Assert.False(tree.HasCycles);
        Assert.Equal([0, 1, 2], tree.ReachableFrom(0));
        Assert.Equal([3], tree.ReachableFrom(3));
        chain.Add(Wormhole(MouthPlacement.At(2, new Double3(10, 0, 0)), MouthPlacement.At(0, new Double3(10, 0, 0))));
        Assert.True(new WormholeSceneGraph<CompactFlareProfile>(4, chain).HasCycles);
    }
}
