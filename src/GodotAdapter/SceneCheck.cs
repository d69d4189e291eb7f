using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Godot;

namespace XPrimeRay.GodotAdapter;

/// <summary>What "Tools → xPRIMEray: check scene" prints: a one-line summary, what is worked around, and what stops a render.</summary>
public sealed record SceneCheckReport(string Summary, IReadOnlyList<string> Warnings, IReadOnlyList<string> Errors);

/// <summary>
/// Checks a scene the way GrinFilmCamera starts a frame (<see cref="FilmFrame.TryStart"/>): the shared mapping, the
/// snapshot build and, for a metric scene, whether the camera can see through the metric — without rendering.
/// </summary>
public static class SceneCheck
{
    public static SceneCheckReport Run(GodotNode root, string sceneName)
    {
        var warnings = new List<string>();
        var errors = new List<string>();
        SceneDescription scene;
        try { scene = GodotSceneMapper.Map(root, warnings, sceneName); }
        catch (GodotSceneException e) { return new SceneCheckReport("the scene cannot be rendered:", warnings, e.Errors.Select(x => x.ToString()).ToArray()); }
        if (scene.Metric is { } metric)
        {
            try { TransportSelector.CheckCamera(metric, scene.Camera); }
            catch (MetricSetupException e) { errors.Add(e.Message); }
        }
        try { RendererCore.Snapshot.SnapshotBuilder.Build(scene); }
        catch (SnapshotBuildException e) { errors.Add(e.Message); }
        string metricPart = scene.Metric is { } m ? $", a {m.Kind} metric" + (m.Disk is not null ? " with a disk" : "") : "";
        string summary = $"{scene.Fields.Count} field(s), {scene.Primitives.Count + scene.MeshInstances.Count} object(s){metricPart}, film {scene.Camera.Width}x{scene.Camera.Height}.";
        return new SceneCheckReport(summary, warnings, errors);
    }
}
