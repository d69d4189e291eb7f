using System;
using System.CommandLine;
using System.Globalization;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Tracing;

namespace XPrimeRay.Cli.Commands;

/// <summary><c>xprimeray trace SCENE.json --from x,y,z --dir dx,dy,dz [--json]</c>: one chosen ray, fully reported.</summary>
internal static class TraceCommand
{
    public static Command Create()
    {
        var scene = new Argument<string>("scene") { Description = "Scene file whose fields (and geometry) the ray traverses." };
        var from = new Option<Double3>("--from") { Description = "Ray origin x,y,z (world units).", Required = true, CustomParser = VectorArgument.Parse };
        var dir = new Option<Double3>("--dir") { Description = "Ray direction dx,dy,dz (normalised for you).", Required = true, CustomParser = VectorArgument.Parse };
        var escape = new Option<double?>("--escape-radius") { Description = "Escape radius (overrides the scene).", CustomParser = r => ValueArguments.FiniteNumber(r) };
        var integrator = new Option<IntegratorKind?>("--integrator") { Description = "Euler, Midpoint, RK4, RKF45, DOPRI5 or Verlet (overrides the scene).", CustomParser = r => ValueArguments.Choice<IntegratorKind>(r) };
        var tol = new Option<double?>("--tol") { Description = "Local error tolerance of RKF45/DOPRI5 (overrides the scene).", CustomParser = r => ValueArguments.FiniteNumber(r) };
        var step = new Option<double?>("--step") { Description = "Nominal step length for fixed-step integrators (overrides the scene).", CustomParser = r => ValueArguments.FiniteNumber(r) };
        var maxSteps = new Option<int?>("--max-steps") { Description = "Step limit (overrides the scene).", CustomParser = r => ValueArguments.WholeNumber(r) };
        var json = new Option<bool>("--json") { Description = "Print JSON (termination, final_position, final_direction, path_length, steps, segments, hit)." };

        var command = new Command("trace", "Trace one ray through a scene and report how it ended.") { scene, from, dir, escape, integrator, tol, step, maxSteps, json };
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            string path = parse.GetValue(scene)!;
            SceneArgument.RequireExisting(path);
            TraceReport report = SingleRayTracer.Trace(new TraceRequest
            {
                ScenePath = path,
                From = parse.GetValue(from),
                Direction = parse.GetValue(dir),
                EscapeRadius = parse.GetValue(escape),
                Integrator = parse.GetValue(integrator),
                Tolerance = parse.GetValue(tol),
                StepLength = parse.GetValue(step),
                MaxSteps = parse.GetValue(maxSteps),
            });
            if (parse.GetValue(json)) WriteJson(report); else WriteText(report);
            return ExitCodes.Ok;
        }));
        return command;
    }

    private static void WriteJson(TraceReport r) => JsonOutput.Write(w =>
    {
        Double3 finalPosition = r.Hit?.Position ?? r.Transport.Final.Position;
        w.WriteStartObject();
        w.WriteString("termination", JsonOutput.Snake(r.Termination));
        w.WriteNumber("termination_code", (int)r.Termination);
        w.Vector("final_position", finalPosition);
        w.Vector("final_direction", r.Transport.Final.Direction);
        w.WriteNumber("path_length", r.PathLength);
        w.WriteNumber("steps", r.Transport.Steps);
        w.WriteNumber("rejected_steps", r.Transport.RejectedSteps);
        w.WriteString("integrator", r.Integrator);
        w.WriteNumber("tolerance", r.Tolerance);
        w.WriteNumber("segment_count", r.Segments.Count);
        w.WriteStartArray("segments");
        foreach (RaySeg s in r.Segments)
        {
            w.WriteStartObject();
            w.Vector("a", s.A);
            w.Vector("b", s.B);
            w.WriteNumber("traveled_b", s.TraveledB);
            w.WriteNumber("radius_bound", s.RadiusBound);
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
            w.WriteNumber("path_length", r.PathLength);
            w.WriteEndObject();
        }
        else w.WriteNull("hit");
        w.WriteEndObject();
    });

    private static void WriteText(TraceReport r)
    {
        var inv = CultureInfo.InvariantCulture;
        Double3 p = r.Hit?.Position ?? r.Transport.Final.Position;
        Console.WriteLine(string.Create(inv, $"termination:     {JsonOutput.Snake(r.Termination)}"));
        Console.WriteLine(string.Create(inv, $"final position:  {p}"));
        Console.WriteLine(string.Create(inv, $"final direction: {r.Transport.Final.Direction}"));
        Console.WriteLine(string.Create(inv, $"path length:     {r.PathLength:R}"));
        Console.WriteLine(string.Create(inv, $"steps:           {r.Transport.Steps} ({r.Transport.RejectedSteps} rejected), {r.Segments.Count} segments, {r.Integrator}"));
        if (r.Hit is { } h) Console.WriteLine(string.Create(inv, $"hit:             {r.HitPath} at {h.Position}, normal {h.Normal}"));
    }
}
