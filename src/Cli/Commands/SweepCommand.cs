using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Farm;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.Cli.Commands;

/// <summary>
/// <c>xprimeray sweep SCENE --vary KEY=V1,V2,… --out DIR</c>: renders every combination of the values (locally, one point,
/// or as a Slurm array / Kubernetes Indexed Job with <c>--emit</c>) and writes an index linking images to values and hashes.
/// </summary>
internal static class SweepCommand
{
    private enum Emit { Slurm, K8s }

    public static Command Create()
    {
        var scene = new Argument<string>("scene") { Description = "Scene file." };
        var vary = new Option<string[]>("--vary") { Description = "KEY=V1,V2,…: a --set key (metric.spin, film.exposure, raymarch.tolerance…) or camera.inclination (degrees from the camera's up vector, azimuth and distance kept); repeatable, the first varies slowest.", Required = true, AllowMultipleArgumentsPerToken = false };
        var outDir = new Option<string>("--out") { Description = "Folder for the images, index.csv and index.json (created if missing).", Required = true };
        var width = new Option<int?>("--width") { Description = "Film width for every point.", CustomParser = r => ValueArguments.WholeNumber(r) };
        var height = new Option<int?>("--height") { Description = "Film height for every point.", CustomParser = r => ValueArguments.WholeNumber(r) };
        var spp = new Option<int?>("--spp") { Description = "Samples per pixel for every point.", CustomParser = r => ValueArguments.WholeNumber(r) };
        var seed = new Option<ulong?>("--seed") { Description = "Seed for every point.", CustomParser = r => ValueArguments.Seed(r) };
        var set = new Option<string[]>("--set") { Description = "GROUP.KEY=VALUE for every point, repeatable (render --set).", AllowMultipleArgumentsPerToken = false };
        var preset = new Option<ResearchPreset?>("--preset") { Description = "Research Mode preset (render --preset)." };
        var tier = new Option<IntegratorTier?>("--tier") { Description = "Tier to enforce (render --tier)." };
        var deterministic = new Option<bool>("--deterministic") { Description = "DeterministicMode (render --deterministic)." };
        var backend = new Option<string>("--backend") { Description = "core or legacy (render --backend).", DefaultValueFactory = _ => "core" };
        var threads = new Option<int>("--threads") { Description = "Worker threads per render.", DefaultValueFactory = _ => Environment.ProcessorCount, CustomParser = ValueArguments.WholeNumber };
        var tone = new Option<ToneCurve>("--tonemap") { Description = "Tone curve of the PNGs.", DefaultValueFactory = _ => ToneCurve.AcesFitted, CustomParser = ValueArguments.Choice<ToneCurve> };
        var linear = new Option<bool>("--linear") { Description = "Also write each point's linear radiance (SCENE-iiii.pfm)." };
        var quiet = new Option<bool>("--quiet", "-q") { Description = "No progress lines." };
        var force = new Option<bool>("--force") { Description = "Render every point, even one whose image is already there as this sweep would write it (same configuration hash, every row, same tone curve)." };
        var point = new Option<int?>("--point") { Description = "Render only point I (0-based, index.csv's numbering).", CustomParser = r => ValueArguments.WholeNumber(r) };
        var pointFromEnv = new Option<bool>("--point-from-env") { Description = "Render only the point of this array task (SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX): what --emit's tasks run." };
        var emit = new Option<Emit?>("--emit") { Description = "Render nothing here: write a Slurm submission script (slurm) or Kubernetes Indexed Job (k8s) with one task per point.", CustomParser = r => ValueArguments.Choice<Emit>(r) };
        var jobFile = new Option<string?>("--job-file") { Description = "With --emit: write the script or manifest to FILE (default: standard output)." };
        var cpus = new Option<int>("--cpus-per-task") { Description = "With --emit: CPUs (and threads) per task.", DefaultValueFactory = _ => 1, CustomParser = ValueArguments.WholeNumber };
        var program = new Option<string[]>("--program") { Description = "With --emit: how tasks start xprimeray, word by word.", AllowMultipleArgumentsPerToken = false };
        var partition = new Option<string?>("--partition") { Description = "With --emit slurm: sbatch --partition." };
        var time = new Option<string?>("--time") { Description = "With --emit slurm: sbatch --time per task." };
        var image = new Option<string?>("--image") { Description = "With --emit k8s: container image with xprimeray." };
        var claim = new Option<string?>("--claim") { Description = "With --emit k8s: PersistentVolumeClaim holding the scene and --out (mounted at the same path, --mount)." };
        var mount = new Option<string?>("--mount") { Description = "With --emit k8s: where the claim is mounted (the scene and --out must be under it)." };
        var command = new Command("sweep", "Render a scene over every combination of parameter values, with an index of images, values and config hashes.")
        {
            scene, vary, outDir, width, height, spp, seed, set, preset, tier, deterministic, backend, threads, tone, linear, quiet, force, point, pointFromEnv,
            emit, jobFile, cpus, program, partition, time, image, claim, mount,
        };
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            string scenePath = Path.GetFullPath(parse.GetValue(scene)!);
            SceneArgument.RequireExisting(scenePath);
            Emit? target = parse.GetValue(emit);
            foreach (var (option, applies) in new (Option Option, bool Applies)[]
            {
                (jobFile, target is not null), (cpus, target is not null), (program, target is not null), (partition, target == Emit.Slurm),
                (time, target == Emit.Slurm), (image, target == Emit.K8s), (claim, target == Emit.K8s), (mount, target == Emit.K8s),
            })
                if (!applies && parse.GetResult(option) is { Implicit: false })
                    throw new UsageException($"{option.Name} applies only {(option == partition || option == time ? "with --emit slurm" : option == image || option == claim || option == mount ? "with --emit k8s" : "with --emit")}.");
            if (parse.GetValue(point) is not null && parse.GetValue(pointFromEnv)) throw new UsageException("give --point or --point-from-env, not both.");
            if (target is not null && (parse.GetValue(point) is not null || parse.GetValue(pointFromEnv))) throw new UsageException("--emit writes jobs for every point; drop --point.");
            if (parse.GetValue(threads) < 1) throw new UsageException($"--threads must be at least 1 (got {parse.GetValue(threads)}).");

            string[] axesText = parse.GetValue(vary) ?? [];
            var settings = new SweepSettings
            {
                ScenePath = scenePath, OutputFolder = Path.GetFullPath(parse.GetValue(outDir)!),
                Axes = axesText.Select(SweepAxis.Parse).ToList(), FixedSets = parse.GetValue(set) ?? [],
                Width = parse.GetValue(width), Height = parse.GetValue(height), SamplesPerPixel = parse.GetValue(spp), Seed = parse.GetValue(seed),
                Threads = parse.GetValue(threads), Backend = ParseBackend(parse.GetValue(backend)!), ToneCurve = parse.GetValue(tone), Linear = parse.GetValue(linear),
                CommandLine = CommandLineText.Of(parse),
                Research = new ResearchModeConfig
                {
                    Enabled = parse.GetValue(preset) is { } p && p != ResearchPreset.Off || parse.GetValue(tier) is not null,
                    Preset = parse.GetValue(preset) ?? ResearchPreset.Off, Tier = parse.GetValue(tier), DeterministicMode = parse.GetValue(deterministic),
                },
            };
            bool silent = parse.GetValue(quiet);
            IReadOnlyList<SweepPoint> points = SweepPlan.Prepare(settings);

            int? only = parse.GetValue(point);
            if (parse.GetValue(pointFromEnv))
            {
                var slot = TaskSlot.Resolve(null, points.Count, SplitMode.Tiles, TaskSlot.ProcessEnvironment);
                only = slot.Index;
            }
            if (only is { } single)
            {
                if (single < 0 || single >= points.Count) throw new UsageException($"--point must be in 0..{points.Count - 1} for this sweep's {points.Count} points (got {single}).");
                RenderPoint(settings, points[single], points.Count, silent, parse.GetValue(force));
                return ExitCodes.Ok;
            }
            foreach (string f in SweepPlan.WriteIndex(settings, points)) if (!silent) Console.Error.WriteLine($"wrote {f}");
            if (target is { } kind)
            {
                var inv = CultureInfo.InvariantCulture;
                int c = parse.GetValue(cpus);
                if (c < 1) throw new UsageException($"--cpus-per-task must be at least 1 (got {c}).");
                string[] prog = parse.GetValue(program) is { Length: > 0 } pr ? pr : kind == Emit.K8s ? ["xprimeray"] : FarmProgram.This();
                var task = new List<string>([.. prog, "sweep", scenePath]);
                foreach (string a in axesText) task.AddRange(["--vary", a]);
                task.AddRange(["--out", settings.OutputFolder]);
                void Add(string name, object? value) { if (value is not null) task.AddRange([name, Convert.ToString(value, inv)!]); }
                Add("--width", settings.Width); Add("--height", settings.Height); Add("--spp", settings.SamplesPerPixel); Add("--seed", settings.Seed);
                foreach (string s in settings.FixedSets) Add("--set", s);
                Add("--preset", parse.GetValue(preset)); Add("--tier", parse.GetValue(tier));
                if (settings.Research.DeterministicMode) task.Add("--deterministic");
                Add("--backend", parse.GetValue(backend)); Add("--tonemap", settings.ToneCurve);
                if (settings.Linear) task.Add("--linear");
                if (parse.GetValue(force)) task.Add("--force");
                task.Add("--point-from-env");
                string name = FarmNames.Label(Path.GetFileNameWithoutExtension(scenePath) + "-sweep");
                string text;
                if (kind == Emit.Slurm)
                {
                    task.AddRange(["--threads", SlurmScript.Threads]);
                    text = SlurmScript.WriteArray(name, points.Count, c, Path.Combine(settings.OutputFolder, name), new SlurmOptions { Partition = parse.GetValue(partition), TimeLimit = parse.GetValue(time) },
                        task, null, $"sweep of {Path.GetFileName(scenePath)} over {SweepPlan.Describe(settings.Axes, settings.Axes.Select(a => string.Join("|", a.Values)).ToList())}: {points.Count} array tasks, one per point");
                }
                else
                {
                    string root = parse.GetValue(mount) ?? throw new UsageException("--emit k8s needs --mount (where the claim is mounted; the scene and --out must be under it).");
                    foreach (string path in new[] { scenePath, settings.OutputFolder })
                        if (!path.StartsWith(root.TrimEnd('/') + "/", StringComparison.Ordinal)) throw new UsageException($"'{path}' is not under --mount {root}: only the shared claim is visible to every pod.");
                    task.AddRange(["--threads", c.ToString(inv)]);
                    text = KubernetesJobs.WriteIndexed(name, points.Count, c, new KubernetesOptions
                    {
                        Image = parse.GetValue(image) ?? throw new UsageException("--emit k8s needs --image."),
                        Claim = parse.GetValue(claim) ?? throw new UsageException("--emit k8s needs --claim."),
                        MountPath = root, Parallelism = points.Count,
                    }, task, null);
                }
                if (parse.GetValue(jobFile) is { } file)
                {
                    OutputPathCheck.EnsureWritable(file);
                    AtomicFileWriter.Write(file, s => s.Write(System.Text.Encoding.UTF8.GetBytes(text)));
                    if (!silent) Console.Error.WriteLine($"wrote {file}");
                }
                else Console.Out.Write(text);
                return ExitCodes.Ok;
            }
            foreach (SweepPoint each in points) RenderPoint(settings, each, points.Count, silent, parse.GetValue(force));
            return ExitCodes.Ok;
        }));
        return command;
    }

    private static void RenderPoint(SweepSettings settings, SweepPoint p, int count, bool quiet, bool force)
    {
        if (!force && SweepPlan.IsRendered(p))
        {
            if (!quiet)
                Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture,
                    $"point {p.Index + 1}/{count} ({SweepPlan.Describe(settings.Axes, p.Values)}): kept {p.Request.OutputPng} (already rendered with config {p.ConfigHash}; --force renders it again)"));
            return;
        }
        RenderOutcome o = HeadlessRenderer.Run(p.Request);
        if (quiet) return;
        Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture,
            $"point {p.Index + 1}/{count} ({SweepPlan.Describe(settings.Axes, p.Values)}): {o.WallSeconds:F2} s, config {p.ConfigHash} → {string.Join(", ", o.WrittenFiles)}"));
    }

    private static XPrimeRay.RendererCore.RenderBackends.BackendMode ParseBackend(string text)
    {
        try { return XPrimeRay.RendererCore.RenderBackends.BackendSelector.Parse(text); }
        catch (FormatException e) { throw new UsageException(e.Message); }
    }
}
