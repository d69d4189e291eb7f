#nullable enable
using Godot;
using XPrimeRay.GodotAdapter;

namespace XPrimeRay.Addon;

/// <summary>A Label that shows the film camera's last RenderStep: time, rows, segments, progress and guard counts.</summary>
[GlobalClass]
public partial class PerfReadout : Label
{
    /// <summary>GrinFilmCamera to watch; empty finds the first one in the scene tree.</summary>
    [Export] public NodePath CameraPath { get; set; } = new();

    public override void _Process(double delta)
    {
        var camera = GrinFilmCamera.Find(this, CameraPath);
        if (camera?.Orchestrator is not { } o) { Text = "xPRIMEray: no film camera rendering"; return; }
        Text = Readouts.Perf(camera.LastStep, o.Telemetry, o.SamplePassesDone, camera.Snapshot?.Camera.SamplesPerPixel ?? 1, o.NextRow, o.Film.Height)
               + (camera.Warnings.Count > 0 ? $"\n{camera.Warnings.Count} scene warning(s): see the Output panel" : "");
    }
}
