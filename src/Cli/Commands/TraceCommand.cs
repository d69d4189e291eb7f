using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.Json;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Tracing;

namespace XPrimeRay.Cli.Commands;

/// <summary>
/// <c>xprimeray trace [SCENE.json] --from x,y,z --dir dx,dy,dz [--metric TYPE and its parameters] [--json]
/// [--segments FILE]</c>: one chosen ray, fully reported. In a metric (the scene's, or --metric) the direction is
/// read in the observer's local frame and the report adds the chart, first integrals and their drift. The metric
/// options are generated from the metric parameter declarations (<see cref="MetricTraceOption"/>) and checked by the
/// scene reader's rules.
/// </summary>
internal static class TraceCommand
{
    public static Command Create()
    {
        var scene = new Argument<string?>("scene") { Description = "Scene file whose fields (and geometry) the ray traverses; optional with --metric.", Arity = ArgumentArity.ZeroOrOne };
        var from = new Option<Double3>("--from") { Description = "Ray origin x,y,z (world units).", Required = true, CustomParser = VectorArgument.Parse };
        var dir = new Option<Double3>("--dir") { Description = "Ray direction dx,dy,dz (normalised for you).", Required = true, CustomParser = VectorArgument.Parse };
        // Shared with GRIN traces (the scene's "render" settings); with a metric they set its escapeRadius, integrator, … instead.
        var escape = new Option<double?>("--escape-radius") { Description = "Escape radius (overrides the scene's render or metric value).", CustomParser = r => ValueArguments.FiniteNumber(r) };
        var integrator = new Option<IntegratorKind?>("--integrator") { Description = "Euler, Midpoint, RK4, RKF45, DOPRI5, Verlet or ImplicitMidpoint; geodesics: RK4, RKF45 or DOPRI5 (overrides the scene).", CustomParser = r => ValueArguments.Choice<IntegratorKind>(r) };
        var tol = new Option<double?>("--tol") { Description = "Local error tolerance of RKF45/DOPRI5 (overrides the scene's render or metric tolerance).", CustomParser = r => ValueArguments.FiniteNumber(r) };
        var step = new Option<double?>("--step") { Description = "Nominal step length for fixed-step integrators (overrides the scene).", CustomParser = r => ValueArguments.FiniteNumber(r) };
        var maxSteps = new Option<int?>("--max-steps") { Description = "Step limit (overrides the scene).", CustomParser = r => ValueArguments.WholeNumber(r) };
        var metric = new Option<MetricKind?>("--metric") { Description = $"Trace a null geodesic of this metric: {string.Join(", ", Enum.GetNames<MetricKind>())} (overrides the scene's).", CustomParser = r => ValueArguments.Choice<MetricKind>(r) };
        var segmentsFile = new Option<string?>("--segments") { Description = "Write the whole segment chain to this JSON file." };
        var json = new Option<bool>("--json") { Description = "Print JSON (termination, final_position, final_direction, path_length, steps, segments, hit)." };
        string[] shared = [escape.Name, integrator.Name, tol.Name, step.Name, maxSteps.Name];
        (MetricTraceOption Spec, Option<IReadOnlyList<MetricValue>?> Option)[] metricOptions = MetricTraceOption.All
            .Where(o => !shared.Contains(o.Name))
            .Select(o => (o, new Option<IReadOnlyList<MetricValue>?>(o.Name) { Description = o.Description, HelpName = o.ValueName, CustomParser = r => ParseMetricOption(o, r) }))
            .ToArray();

        var command = new Command("trace", "Trace one ray through a scene and report how it ended.") { scene, from, dir, escape, integrator, tol, step, maxSteps, metric };
        foreach ((_, Option<IReadOnlyList<MetricValue>?> o) in metricOptions) command.Options.Add(o);
        var confine = new Option<bool>("--confine") { Description = "Refuse files the scene references outside its folder (absolute paths, ../, res://../, links leading out): for rendering scenes written by others." };
        command.Options.Add(segmentsFile);
        command.Options.Add(json);
        command.Options.Add(confine);
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            string? path = parse.GetValue(scene);
            if (path is not null) SceneArgument.RequireExisting(path);
            var given = new List<MetricOptionValue>();
            foreach ((MetricTraceOption spec, Option<IReadOnlyList<MetricValue>?> o) in metricOptions)
                if (parse.GetValue(o) is { } values)
                    for (int i = 0; i < values.Count; i++) given.Add(new MetricOptionValue(spec.Parameters[i], values[i]));
            TraceReport report = SingleRayTracer.Trace(new TraceRequest
            {
                ScenePath = path,
                Confine = parse.GetValue(confine),
                From = parse.GetValue(from),
                Direction = parse.GetValue(dir),
                EscapeRadius = parse.GetValue(escape),
                Integrator = parse.GetValue(integrator),
                Tolerance = parse.GetValue(tol),
                StepLength = parse.GetValue(step),
                MaxSteps = parse.GetValue(maxSteps),
                Metric = parse.GetValue(metric),
                MetricOptions = given,
            });
            if (parse.GetValue(segmentsFile) is { } file) WriteSegmentsFile(file, report);
            if (parse.GetValue(json)) WriteJson(report); else WriteText(report);
            return ExitCodes.Ok;
        }));
        return command;
    }

    private static IReadOnlyList<MetricValue>? ParseMetricOption(MetricTraceOption option, System.CommandLine.Parsing.ArgumentResult result)
    {
        string text = result.Tokens.Count > 0 ? result.Tokens[0].Value : "";
        if (option.TryParse(text, out IReadOnlyList<MetricValue> values, out string error)) return values;
        result.AddError(error + ".");
        return null;
    }

    private static void WriteJson(TraceReport r) => JsonOutput.Write(w =>
    {
        Double3 finalPosition = r.Hit?.Position ?? r.Transport.Final.Position;
        w.WriteStartObject();
        w.WriteString("termination", JsonOutput.Snake(r.Termination));
        w.WriteNumber("termination_code", (int)r.Termination);
        w.Vector("final_position", finalPosition);
        w.Vector("final_direction", r.Transport.Final.Direction);
        w.FiniteOrNull("path_length", r.PathLength);
        w.WriteNumber("steps", r.Transport.Steps);
        w.WriteNumber("rejected_steps", r.Transport.RejectedSteps);
        w.WriteString("integrator", r.Integrator);
        w.WriteNumber("tolerance", r.Tolerance);
        w.WriteNumber("segment_count", r.Segments.Count);
        w.WriteNumber("capped_radius_bounds", r.Transport.CappedRadiusBounds);
        WriteSegments(w, r.Segments);
        w.WriteNumber("interface_loss", r.Transport.InterfaceLoss);
        w.WriteStartArray("interfaces");
        foreach (var e in r.Interfaces)
        {
            w.WriteStartObject();
            w.WriteString("event", JsonOutput.Snake(e.Event));
            w.WriteNumber("segment", e.Segment);
            w.Vector("position", e.Position);
            w.FiniteOrNull("path_length", e.PathLength);
            w.FiniteOrNull("followed_weight", e.FollowedWeight);
            w.FiniteOrNull("other_branch_weight", e.OtherBranchWeight);
            w.WriteEndObject();
        }
        w.WriteEndArray();
        if (r.Hit is { } h)
        {
            w.WriteStartObject("hit");
            w.WriteString("entity", r.HitPath);
            w.WriteNumber("instance", h.InstanceIndex);
            w.Vector("position", h.Position);
            w.Vector("normal", h.Normal);
            w.FiniteOrNull("path_length", r.PathLength);
            w.WriteEndObject();
        }
        else w.WriteNull("hit");
        if (r.Geodesic is { } g) WriteGeodesic(w, g);
        if (r.Atlas is { } atlas) WriteAtlas(w, atlas);
        w.WriteEndObject();
    });

    private static void WriteAtlas(Utf8JsonWriter w, XPrimeRay.SceneHost.Tracing.AtlasTraceInfo a)
    {
        w.WriteStartObject("atlas");
        w.WriteNumber("start_universe", a.StartUniverse);
        w.WriteNumber("final_universe", a.FinalUniverse);
        w.WriteNumber("mouth_visits", a.MouthVisits);
        w.WriteStartArray("crossings");
        foreach (var c in a.Crossings)
        {
            w.WriteStartObject();
            w.WriteNumber("wormhole", c.Wormhole);
            w.WriteNumber("from_universe", c.FromUniverse);
            w.WriteNumber("to_universe", c.ToUniverse);
            w.Vector("from_point", c.FromPoint);
            w.Vector("to_point", c.ToPoint);
            w.FiniteOrNull("path_length", c.PathLength);
            w.WriteEndObject();
        }
        w.WriteEndArray();
        w.WriteEndObject();
    }

    private static void WriteGeodesic(Utf8JsonWriter w, GeodesicTraceInfo g)
    {
        w.WriteString("metric", g.Metric);
        w.WriteString("observer", JsonOutput.Snake(g.Observer));
        if (g.Settings is { } m) MetricSettingsJson.Write(w, m);
        w.WriteStartObject("chart");
        w.WriteString("coordinates", JsonOutput.Snake(g.Chart));
        w.WriteNumber("side", g.Side);
        w.WriteString("side_name", g.Side < 0 ? "far" : "near");
        w.WriteEndObject();
        Four(w, "final_chart_coordinates", g.FinalCoordinates);
        Four(w, "final_chart_momentum", g.FinalMomentum);
        Number(w, "energy", g.Final.Energy);
        Number(w, "angular_momentum_z", g.Final.AngularMomentumZ);
        Number(w, "impact_parameter", g.Initial.ImpactParameter);
        Number(w, "carter_q", g.Initial.Carter);
        Number(w, "max_null_violation", g.MaxNullViolation);
        w.WriteStartObject("drift");
        Number(w, "energy", Relative(g.Final.Energy - g.Initial.Energy, g.Initial.Energy));
        Number(w, "angular_momentum_z", Relative(g.Final.AngularMomentumZ - g.Initial.AngularMomentumZ, Math.Max(Math.Abs(g.Initial.AngularMomentumZ), Math.Abs(g.Initial.Energy))));
        Number(w, "carter_q", Relative(g.Final.Carter - g.Initial.Carter, Math.Max(Math.Abs(g.Initial.Carter), g.Initial.Energy * g.Initial.Energy)));
        w.WriteEndObject();
        w.WriteBoolean("hit_disk", g.HitDisk);
        if (g.HitDisk)
        {
            Number(w, "disk_radius", g.DiskRadius);
            Number(w, "disk_frequency_ratio", g.DiskFrequencyRatio);
        }
        Number(w, "infinity_frequency_ratio", g.InfinityFrequencyRatio);
    }

    /// <summary>|Δ|/scale; scales of L_z and Q fall back to E and E² so rays with L_z = 0 or Q = 0 get a finite drift.</summary>
    private static double Relative(double delta, double scale) => scale != 0 ? Math.Abs(delta / scale) : Math.Abs(delta);

    private static void Number(Utf8JsonWriter w, string name, double v) => w.FiniteOrNull(name, v);

    private static void Four(Utf8JsonWriter w, string name, in Vector4d v)
    {
        w.WriteStartArray(name);
        for (int i = 0; i < 4; i++) w.FiniteOrNull(v[i]);
        w.WriteEndArray();
    }

    /// <summary>The chain as a "segments" array of {a, b, traveled_b, radius_bound} (shared by --json and --segments).</summary>
    private static void WriteSegments(Utf8JsonWriter w, IReadOnlyList<RaySeg> segments)
    {
        w.WriteStartArray("segments");
        foreach (RaySeg s in segments)
        {
            w.WriteStartObject();
            w.Vector("a", s.A);
            w.Vector("b", s.B);
            w.FiniteOrNull("traveled_b", s.TraveledB);
            w.FiniteOrNull("radius_bound", s.RadiusBound);
            w.WriteEndObject();
        }
        w.WriteEndArray();
    }

    private static void WriteSegmentsFile(string path, TraceReport r)
    {
        using var stream = new MemoryStream();
        using (var w = new Utf8JsonWriter(stream, new JsonWriterOptions { Indented = true }))
        {
            w.WriteStartObject();
            w.WriteString("termination", JsonOutput.Snake(r.Termination));
            w.WriteNumber("segment_count", r.Segments.Count);
            WriteSegments(w, r.Segments);
            w.WriteEndObject();
        }
        try { XPrimeRay.SceneHost.Output.AtomicFileWriter.WriteAllBytes(path, stream.ToArray()); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException)
        {
            throw new UsageException($"cannot write --segments '{path}': {e.Message}");
        }
    }

    private static void WriteText(TraceReport r)
    {
        var inv = CultureInfo.InvariantCulture;
        Double3 p = r.Hit?.Position ?? r.Transport.Final.Position;
        Console.WriteLine(string.Create(inv, $"termination:     {JsonOutput.Snake(r.Termination)}"));
        Console.WriteLine(string.Create(inv, $"final position:  {p}"));
        Console.WriteLine(string.Create(inv, $"final direction: {r.Transport.Final.Direction}"));
        Console.WriteLine(string.Create(inv, $"path length:     {r.PathLength:R}"));
        Console.WriteLine(string.Create(inv, $"steps:           {r.Transport.Steps} ({r.Transport.RejectedSteps} rejected), {r.Segments.Count} segments, {r.Integrator}"));
        foreach (var e in r.Interfaces)
            Console.WriteLine(string.Create(inv, $"interface:       {JsonOutput.Snake(e.Event)} at {e.Position} (followed weight {e.FollowedWeight:G6}, other branch {e.OtherBranchWeight:G6})"));
        if (r.Hit is { } h) Console.WriteLine(string.Create(inv, $"hit:             {r.HitPath} at {h.Position}, normal {h.Normal}"));
        if (r.Transport.CappedRadiusBounds is var capped and > 0)
            Console.WriteLine(string.Create(inv, $"note:            {capped} segment(s) crossed an unbounded ∇n (e.g. a pole of the index formula): their envelope radius is the arc-length bound √(L² − |AB|²)/2"));
        if (r.Geodesic is { } g)
        {
            Console.WriteLine(string.Create(inv, $"metric:          {g.Metric} ({g.Chart} chart, {(g.Side < 0 ? "far" : "near")} side), {g.Observer} observer"));
            Console.WriteLine(string.Create(inv, $"final chart x:   {g.FinalCoordinates}"));
            Console.WriteLine(string.Create(inv, $"E, L_z, b, Q:    {g.Initial.Energy:G10}, {g.Initial.AngularMomentumZ:G10}, {g.Initial.ImpactParameter:G10}, {g.Initial.Carter:G10}"));
            Console.WriteLine(string.Create(inv, $"drift E, L_z, Q: {Math.Abs(g.Final.Energy - g.Initial.Energy):G3}, {Math.Abs(g.Final.AngularMomentumZ - g.Initial.AngularMomentumZ):G3}, {Math.Abs(g.Final.Carter - g.Initial.Carter):G3}; max |g(k,k)|/(k^t)² {g.MaxNullViolation:G3}"));
            if (g.HitDisk) Console.WriteLine(string.Create(inv, $"disk:            r = {g.DiskRadius:G6}, g = {g.DiskFrequencyRatio:G6}"));
        }
        if (r.Atlas is { } a)
        {
            Console.WriteLine(string.Create(inv, $"universes:       started in {a.StartUniverse}, ended in {a.FinalUniverse}; {a.MouthVisits} mouth(s) entered, {a.Crossings.Count} throat(s) passed"));
            foreach (var c in a.Crossings)
                Console.WriteLine(string.Create(inv, $"  wormhole {c.Wormhole}: universe {c.FromUniverse} at {c.FromPoint} → universe {c.ToUniverse} at {c.ToPoint}, path {c.PathLength:G10}"));
        }
    }
}
