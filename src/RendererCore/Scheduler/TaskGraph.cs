using System;
using System.Collections.Generic;
using System.Threading;
using System.Threading.Tasks;

namespace XPrimeRay.RendererCore.Scheduler;

/// <summary>A node of a <see cref="TaskGraph"/>.</summary>
public sealed class TaskNode
{
    internal TaskNode(int id, string name, Action<CancellationToken> work, TaskNode[] dependencies)
    {
        Id = id; Name = name; Work = work; Dependencies = dependencies;
    }

    public int Id { get; }
    public string Name { get; }
    public IReadOnlyList<TaskNode> Dependencies { get; }
    internal Action<CancellationToken> Work { get; }
    internal readonly List<TaskNode> Dependents = new();
}

/// <summary>
/// A DAG of work items with explicit dependencies, run on the .NET thread pool. A node starts only after
/// all its dependencies finished; ready nodes start in the order they were added, at most
/// <c>maxParallelism</c> at a time. Cancellation stops starting new nodes; the first failure cancels the rest
/// and is rethrown. Results must not depend on the order in which independent nodes finish — the graph
/// guarantees only the dependency order, so nodes must write disjoint outputs.
/// </summary>
public sealed class TaskGraph
{
    private readonly List<TaskNode> _nodes = new();
    private readonly List<string> _completed = new();

    public IReadOnlyList<TaskNode> Nodes => _nodes;

    /// <summary>Names of the nodes in the order they finished in the last run (for tests and tracing).</summary>
    public IReadOnlyList<string> CompletionOrder { get { lock (_completed) return _completed.ToArray(); } }

    /// <summary>Adds a node that runs <paramref name="work"/> after every node in <paramref name="dependsOn"/>.</summary>
    public TaskNode Add(string name, Action<CancellationToken> work, params TaskNode[] dependsOn)
    {
        foreach (TaskNode d in dependsOn)
            if (!ReferenceEquals(_nodes.Count > d.Id ? _nodes[d.Id] : null, d))
                throw new ArgumentException($"dependency '{d.Name}' of '{name}' belongs to another graph.", nameof(dependsOn));
        var node = new TaskNode(_nodes.Count, name, work, dependsOn);
        foreach (TaskNode d in dependsOn) d.Dependents.Add(node);
        _nodes.Add(node);
        return node;
    }

    /// <summary>Runs every node; throws <see cref="OperationCanceledException"/> if cancelled before finishing.</summary>
    public void Run(int maxParallelism, CancellationToken cancellation = default)
    {
        if (maxParallelism < 1) throw new ArgumentOutOfRangeException(nameof(maxParallelism), "Need at least one worker.");
        lock (_completed) _completed.Clear();
        int[] waiting = new int[_nodes.Count];
        var ready = new SortedSet<int>();
        foreach (TaskNode n in _nodes)
        {
            waiting[n.Id] = n.Dependencies.Count;
            if (waiting[n.Id] == 0) ready.Add(n.Id);
        }
        using var failure = CancellationTokenSource.CreateLinkedTokenSource(cancellation);
        var running = new Dictionary<Task, TaskNode>();
        Exception? firstError = null;
        int done = 0;
        while (done < _nodes.Count)
        {
            while (running.Count < maxParallelism && ready.Count > 0 && !failure.IsCancellationRequested)
            {
                TaskNode node = _nodes[ready.Min];
                ready.Remove(node.Id);
                CancellationToken token = failure.Token;
                running.Add(Task.Run(() => node.Work(token), CancellationToken.None), node);
            }
            if (running.Count == 0) break; // cancelled or failed: nothing more will start
            var keys = new Task[running.Count];
            running.Keys.CopyTo(keys, 0);
            Task finished = keys[Task.WaitAny(keys)];
            TaskNode completed = running[finished];
            running.Remove(finished);
            done++;
            if (finished.IsFaulted || finished.IsCanceled)
            {
                if (finished.IsFaulted) firstError ??= finished.Exception!.InnerException;
                failure.Cancel();
                continue;
            }
            lock (_completed) _completed.Add(completed.Name);
            foreach (TaskNode d in completed.Dependents)
                if (--waiting[d.Id] == 0) ready.Add(d.Id);
        }
        if (firstError is not null && firstError is not OperationCanceledException)
            throw new AggregateException($"task graph node failed: {firstError.Message}", firstError);
        cancellation.ThrowIfCancellationRequested();
        if (done < _nodes.Count) throw new OperationCanceledException("task graph stopped before every node ran.");
    }
}
