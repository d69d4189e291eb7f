using System.IO;
using System.Text.Json;
using XPrimeRay.RendererCore.Telemetry;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>The <c>--stats</c> JSON: counters, per-stage milliseconds and derived rates.</summary>
public static class StatsReport
{
    public static byte[] ToJson(RenderOutcome o, RenderRequest r)
    {
        using var stream = new MemoryStream();
        using (var w = new Utf8JsonWriter(stream, new JsonWriterOptions { Indented = true }))
        {
            RenderStats s = o.Stats;
            w.WriteStartObject();
            w.WriteString("scene", r.ScenePath);
            w.WriteString("name", o.Scene.Name);
            w.WriteNumber("width", o.Film.Width);
            w.WriteNumber("height", o.Film.Height);
            w.WriteNumber("samples_per_pixel", o.Scene.Camera.SamplesPerPixel);
            w.WriteNumber("seed", o.Scene.Render.Seed);
            w.WriteNumber("threads", r.Threads);
            w.WriteString("integrator", o.Scene.Render.Integrator.ToString());
            w.WriteString("transport", o.Scene.Render.Transport.ToString());
            w.WriteNumber("rows_done", o.Film.RowsDone);
            w.WriteNumber("wall_seconds", o.WallSeconds);
            w.WriteNumber("nan_pixels", o.NanPixels);
            w.WriteStartObject("counters");
            w.WriteNumber("rays", s.Rays);
            w.WriteNumber("steps", s.Steps);
            w.WriteNumber("segments", s.Segments);
            w.WriteNumber("candidates", s.Candidates);
            w.WriteNumber("hits", s.Hits);
            w.WriteNumber("escaped", s.Escaped);
            w.WriteNumber("max_steps", s.MaxStepsReached);
            w.WriteNumber("numerical_failures", s.NumericalFailures);
            w.WriteNumber("secondary_rays", s.SecondaryRays);
            w.WriteNumber("secondary_steps", s.SecondarySteps);
            w.WriteNumber("path_depth_limited", s.PathDepthLimited);
            w.WriteNumber("rejected_steps", s.RejectedSteps);
            w.WriteNumber("lane_rays", s.LaneRays);
            w.WriteEndObject();
            w.WriteStartObject("stage_ms");
            foreach (var (stage, ms) in s.StageMilliseconds) w.WriteNumber(stage, ms);
            w.WriteEndObject();
            double transport = s.TransportMilliseconds;
            w.WriteStartObject("rates");
            w.WriteNumber("rays_per_second", o.WallSeconds > 0 ? s.Rays / o.WallSeconds : 0);
            w.WriteNumber("steps_per_second", transport > 0 ? s.Steps / (transport / 1000) : 0);
            w.WriteNumber("segments_per_ray", s.Rays > 0 ? (double)s.Segments / s.Rays : 0);
            w.WriteEndObject();
            // Provenance beside the PFM and NPY files, whose fixed headers cannot hold it (Provenance).
            w.WriteString("software", $"{HeadlessRenderer.Software} {HeadlessRenderer.Version}");
            if (r.CommandLine is { } command) w.WriteString("command_line", command);
            if (r.Frame is { } frame) w.WriteNumber("frame", frame);
            if (o.Config is { } config)
            {
                w.WriteString("config_hash", config.Hash);
                w.WriteStartObject("effective_config");
                foreach (string? key in System.Linq.Enumerable.OrderBy(config.Values.Keys, k => k, System.StringComparer.Ordinal)) w.WriteString(key, config.Values[key]);
                w.WriteEndObject();
            }
            w.WriteNumber("max_constraint_drift", s.MaxConstraintDrift);
            w.WriteNumber("max_segments_per_ray", s.MaxSegmentsPerRay);
            // Curved-hit refinement (docs/GEOMETRY.md): segments re-integrated on the true path, SoftGate fallbacks.
            var rf = o.Film.Refinement;
            w.WriteStartObject("refinement");
            w.WriteNumber("refined_segments", rf.Refined);
            w.WriteNumber("budget_fallbacks", rf.BudgetFallbacks);
            w.WriteNumber("unresolved", rf.Unresolved);
            w.WriteNumber("sub_chords", rf.SubChords);
            w.WriteNumber("retrace_steps", rf.RetraceSteps);
            w.WriteEndObject();
            // Which Pass-2 ran (a device backend's split; absent where all of Pass-2 ran on the host).
            if (s.HasDevicePass2)
            {
                w.WriteStartObject("pass2");
                w.WriteNumber("device_rays", s.DevicePass2Rays);
                w.WriteNumber("host_rays", s.HostPass2Rays);
                w.WriteEndObject();
            }
            // instance_id AOV values and trace's hit instance index this list (instances are sorted by entity path,
            // not in file order), so without it those numbers cannot be mapped back to objects.
            w.WriteStartArray("instances");
            foreach (string path in o.InstancePaths) w.WriteStringValue(path);
            w.WriteEndArray();
            w.WriteStartArray("outputs");
            foreach (string f in o.WrittenFiles) w.WriteStringValue(f);
            w.WriteEndArray();
            w.WriteEndObject();
        }
        return stream.ToArray();
    }
}
