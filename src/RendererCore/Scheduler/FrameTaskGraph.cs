using System;
using System.Collections.Generic;
using System.Threading;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;

namespace XPrimeRay.RendererCore.Scheduler;

/// <summary>
/// A whole frame as a task graph (charter §10): snapshot entities → field TLAS ∥ geometry TLAS ∥ one BLAS per mesh → curvature
/// grid ∥ field grid → assemble → per band Pass-1 → Pass-2 → resolve. Pass-1 of band b+1 overlaps Pass-2
/// of band b; at most <see cref="BandsInFlight"/> bands hold chains at once (Pass-1 of band b waits for
/// Pass-2 of band b − BandsInFlight), which bounds memory. Pass-2 nodes run in band order so the film's
/// valid-row prefix only grows. Every node writes disjoint data, so the image does not depend on timing.
/// </summary>
public static class FrameTaskGraph
{
    public const int BandsInFlight = 2;

    /// <summary>The graph for one frame; <paramref name="result"/> receives the snapshot and film as they are built.</summary>
    public static TaskGraph Build(SceneDescription scene, RenderOptions options, RenderStats stats, FrameGraphResult result)
    {
        var graph = new TaskGraph();
        SnapshotStages? stages = null;
        IBandRenderer? bands = null;
        TaskNode entities = graph.Add("snapshot.entities", _ => { using (new PerfScope(stats, "snapshot")) stages = SnapshotBuilder.Entities(scene, Math.Max(1, options.Threads)); });
        TaskNode fieldTlas = graph.Add("snapshot.fieldTlas", _ => stages!.BuildFieldTlas(), entities);
        TaskNode geometryTlas = graph.Add("snapshot.geometryTlas", _ => stages!.BuildGeometryTlas(), entities);
        TaskNode curvature = graph.Add("snapshot.curvatureGrid", _ => { using (new PerfScope(stats, "curvatureGrid")) stages!.BuildCurvatureGrid(); }, fieldTlas);
        TaskNode fieldGrid = graph.Add("snapshot.fieldGrid", _ => stages!.BuildFieldGrid(), fieldTlas);
        // One BLAS per distinct mesh, independent of each other and of the TLAS stages: they build in parallel.
        var assembleDeps = new List<TaskNode> { geometryTlas, curvature, fieldGrid };
        for (int m = 0; m < scene.Meshes.Count; m++)
        {
            int mesh = m;
            assembleDeps.Add(graph.Add($"snapshot.blas[{mesh}]", _ => { using (new PerfScope(stats, "blas")) stages!.BuildBlas(mesh); }, entities));
        }
        TaskNode assemble = graph.Add("snapshot.assemble", _ =>
        {
            SceneSnapshot snapshot = stages!.Assemble();
            result.Snapshot = snapshot;
            result.Film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
            bands = BandRenderers.Create(snapshot, result.Film, options.MaxSegmentsPerRay, options.Overlay, deferPass2: options.SerialPass2, threads: options.Threads);
        }, assembleDeps.ToArray());

        int height = scene.Camera.Height, rowsPerBand = Math.Max(1, options.RowsPerBand);
        int spp = Math.Max(1, scene.Camera.SamplesPerPixel);
        int bandCount = (height + rowsPerBand - 1) / rowsPerBand;
        var pass2 = new TaskNode[bandCount];
        for (int b = 0; b < bandCount; b++)
        {
            int band = b, y0 = b * rowsPerBand, slot = b % BandsInFlight;
            TaskNode p1 = b >= BandsInFlight
                ? graph.Add($"pass1[{b}]", _ => bands!.Pass1(slot, y0, rowsPerBand, 0, spp, options.Threads, stats), assemble, pass2[b - BandsInFlight])
                : graph.Add($"pass1[{b}]", _ => bands!.Pass1(slot, y0, rowsPerBand, 0, spp, options.Threads, stats), assemble);
            pass2[band] = b > 0
                ? graph.Add($"pass2[{b}]", _ => Pass2(bands!, slot, options, stats, result), p1, pass2[b - 1])
                : graph.Add($"pass2[{b}]", _ => Pass2(bands!, slot, options, stats, result), p1);
        }
        graph.Add("resolve", _ => result.Completed = true, bandCount > 0 ? pass2 : [assemble]);
        return graph;
    }

    /// <summary>Builds and runs the graph; a cancelled frame returns its valid prefix of rows.</summary>
    public static FrameGraphResult Render(SceneDescription scene, RenderOptions options, RenderStats stats)
    {
        var result = new FrameGraphResult();
        TaskGraph graph = Build(scene, options, stats, result);
        try { graph.Run(Math.Max(1, options.Threads), options.Cancellation); }
        catch (OperationCanceledException) when (options.Cancellation.IsCancellationRequested)
        {
            // Cancelled before the snapshot was assembled: an empty film of the frame's size is the valid prefix
            // (zero rows), as Legacy returns, rather than an exception the backend contract does not promise.
            result.Film ??= new FilmBuffer(scene.Camera.Width, scene.Camera.Height);
        }
        catch (AggregateException e) when (e.InnerException is not null)
        {
            System.Runtime.ExceptionServices.ExceptionDispatchInfo.Capture(e.InnerException).Throw();
        }
        return result;
    }

    private static void Pass2(IBandRenderer bands, int slot, RenderOptions options, RenderStats stats, FrameGraphResult result)
    {
        bands.Pass2(slot, options.Threads, options.SerialPass2, stats);
        options.Progress?.Report(new RenderProgress(result.Film!.RowsDone, result.Film.Height));
    }
}

/// <summary>What a frame graph produced (filled in as its nodes run).</summary>
public sealed class FrameGraphResult
{
    public SceneSnapshot? Snapshot { get; internal set; }
    public FilmBuffer? Film { get; internal set; }
    /// <summary>True when every band was rendered.</summary>
    public bool Completed { get; internal set; }
}
