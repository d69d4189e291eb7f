using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using XPrimeRay.RendererCore.Scheduler;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Scheduler;

public class TaskGraphTests
{
    /// <summary>Random DAG: node i depends on a random subset of nodes 0..i−1 (so it is acyclic by construction).</summary>
    private static List<int[]> RandomDag(Random rng, int nodes)
    {
        var deps = new List<int[]>();
        for (int i = 0; i < nodes; i++)
            deps.Add(Enumerable.Range(0, i).Where(_ => rng.NextDouble() < 0.25).ToArray());
        return deps;
    }

    private static TaskNode[] Build(TaskGraph graph, List<int[]> deps, Action<int> work)
    {
        var nodes = new TaskNode[deps.Count];
        for (int i = 0; i < deps.Count; i++)
        {
            int id = i;
            nodes[i] = graph.Add($"n{i}", _ => work(id), deps[i].Select(d => nodes[d]).ToArray());
        }
        return nodes;
    }

    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    [InlineData(3)]
    [InlineData(4)]
    public void EveryNodeStartsAfterAllItsDependenciesFinished(int parallelism)
    {
        var rng = new Random(1000 + parallelism);
        for (int trial = 0; trial < 15; trial++)
        {
            List<int[]> deps = RandomDag(rng, rng.Next(1, 25));
            long[] start = new long[deps.Count];
            long[] finish = new long[deps.Count];
            int[] runs = new int[deps.Count];
            long clock = 0;
            int running = 0, maxRunning = 0;
            int[] spins = deps.Select(_ => rng.Next(0, 20000)).ToArray();
            var graph = new TaskGraph();
            Build(graph, deps, id =>
            {
                int now = Interlocked.Increment(ref running);
                int seen;
                while (now > (seen = Volatile.Read(ref maxRunning)) && Interlocked.CompareExchange(ref maxRunning, now, seen) != seen) { }
                start[id] = Interlocked.Increment(ref clock);
                Interlocked.Increment(ref runs[id]);
                Thread.SpinWait(spins[id]); // uneven node lengths, so independent nodes finish out of order
                finish[id] = Interlocked.Increment(ref clock);
                Interlocked.Decrement(ref running);
            });
            graph.Run(parallelism);

            Assert.All(runs, r => Assert.Equal(1, r));
            for (int i = 0; i < deps.Count; i++)
                foreach (int d in deps[i])
                    Assert.True(start[i] > finish[d], $"trial {trial}: n{i} started at {start[i]} before its dependency n{d} finished at {finish[d]}");
            Assert.InRange(maxRunning, 1, parallelism);
            // CompletionOrder is the order the scheduler observed finishes (two nodes finishing between its waits
            // may be swapped), so it is checked as a permutation that respects every dependency.
            var position = graph.CompletionOrder.Select((name, k) => (name, k)).ToDictionary(t => t.name, t => t.k);
            Assert.Equal(deps.Count, position.Count);
            for (int i = 0; i < deps.Count; i++)
                foreach (int d in deps[i])
                    Assert.True(position[$"n{i}"] > position[$"n{d}"]);
        }
    }

    [Fact]
    public void AtParallelismOneReadyNodesStartInInsertionOrder()
    {
        var rng = new Random(42);
        for (int trial = 0; trial < 20; trial++)
        {
            List<int[]> deps = RandomDag(rng, rng.Next(1, 30));
            var order = new List<int>();
            var graph = new TaskGraph();
            Build(graph, deps, id => order.Add(id));
            graph.Run(1);

            // Oracle: a serial list scheduler that always picks the lowest-numbered node whose dependencies are done.
            var expected = new List<int>();
            bool[] done = new bool[deps.Count];
            while (expected.Count < deps.Count)
            {
                int next = Enumerable.Range(0, deps.Count).First(i => !done[i] && deps[i].All(d => done[d]));
                done[next] = true;
                expected.Add(next);
            }
            Assert.Equal(expected, order);
        }
    }

    [Fact]
    public void CancellationStopsNewNodesAndThrows()
    {
        using var cts = new CancellationTokenSource();
        var ran = new List<string>();
        var graph = new TaskGraph();
        TaskNode a = graph.Add("a", _ => ran.Add("a"));
        TaskNode b = graph.Add("b", _ => { ran.Add("b"); cts.Cancel(); }, a);
        graph.Add("c", _ => ran.Add("c"), b);
        graph.Add("d", _ => ran.Add("d"));
        Assert.ThrowsAny<OperationCanceledException>(() => graph.Run(1, cts.Token));
        // At parallelism 1 the order is a, b (cancels), and then neither c nor d may start.
        Assert.Equal(["a", "b"], ran);
    }

    [Fact]
    public void APreCancelledGraphRunsNothing()
    {
        using var cts = new CancellationTokenSource();
        cts.Cancel();
        int ran = 0;
        var graph = new TaskGraph();
        graph.Add("a", _ => ran++);
        Assert.ThrowsAny<OperationCanceledException>(() => graph.Run(2, cts.Token));
        Assert.Equal(0, ran);
    }

    [Fact]
    public void AFailingNodeCancelsTheRestAndItsExceptionSurfaces()
    {
        var ran = new List<string>();
        var graph = new TaskGraph();
        TaskNode a = graph.Add("a", _ => ran.Add("a"));
        TaskNode boom = graph.Add("boom", _ => throw new InvalidOperationException("node exploded"), a);
        graph.Add("after", _ => ran.Add("after"), boom);
        graph.Add("independent", _ => ran.Add("independent"));
        var e = Assert.Throws<AggregateException>(() => graph.Run(1));
        var inner = Assert.IsType<InvalidOperationException>(e.InnerException);
        Assert.Equal("node exploded", inner.Message);
        Assert.Equal(["a"], ran);
    }

    [Fact]
    public void AFailureCancelsTheTokenOfNodesStillRunning()
    {
        using var started = new ManualResetEventSlim();
        bool sawCancellation = false;
        var graph = new TaskGraph();
        graph.Add("long", token =>
        {
            started.Set();
            // Waits for the failure's cancellation; the 10 s cap only keeps a broken graph from hanging the suite.
            sawCancellation = token.WaitHandle.WaitOne(TimeSpan.FromSeconds(10));
        });
        graph.Add("boom", _ => { started.Wait(); throw new InvalidOperationException("boom"); });
        var e = Assert.Throws<AggregateException>(() => graph.Run(2));
        Assert.IsType<InvalidOperationException>(e.InnerException);
        Assert.True(sawCancellation);
    }

    [Fact]
    public void ADependencyFromAnotherGraphIsRejected()
    {
        var other = new TaskGraph();
        TaskNode foreign = other.Add("foreign", _ => { });
        var graph = new TaskGraph();
        graph.Add("own", _ => { }); // same Id (0) as the foreign node: the check must be by identity, not by Id
        var e = Assert.Throws<ArgumentException>(() => graph.Add("x", _ => { }, foreign));
        Assert.Contains("foreign", e.Message);
        Assert.Single(graph.Nodes);
    }

    [Fact]
    public void ParallelismBelowOneIsRejected()
    {
        var graph = new TaskGraph();
        graph.Add("a", _ => { });
        Assert.Throws<ArgumentOutOfRangeException>(() => graph.Run(0));
    }
}
