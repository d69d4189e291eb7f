using System;
using System.Collections.Generic;
using System.CommandLine;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Animation;
using XPrimeRay.SceneHost.Farm;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.Cli.Commands;

/// <summary>
/// <c>xprimeray farm slurm|k8s SCENE --tasks N -o OUT.png [render options]</c>: writes what a cluster scheduler needs to
/// render a split render and merge it (a Slurm submission script; a Kubernetes Indexed Job and merge Job).
/// </summary>
internal static class FarmCommand
{
    /// <summary>Render options a task line sets itself, or that belong to the merge.</summary>
    private static readonly string[] Managed = ["--task-index", "--task-count", "--split", "-o", "--output", "--threads", "--linear", "--aov", "--stats",
        "--tonemap", "--exr-precision", "--frames", "--movie", "--overlay", "--polylines", "--debug-pixel", "--time-budget", "-q", "--quiet"];

    public static Command Create()
    {
        var farm = new Command("farm", "Write the jobs that render a scene as a split render on a cluster and merge it.");
        farm.Subcommands.Add(Slurm());
        farm.Subcommands.Add(Kubernetes());
        return farm;
    }

    /// <summary>The options both schedulers share; <see cref="Job"/> reads them.</summary>
    private sealed class Shared
    {
        public readonly Argument<string> Scene = new("scene") { Description = "Scene file; render options (--width, --spp, --set …) may follow it and are given to every task." };
        public readonly Option<string> Output = new("--output", "-o") { Description = "The merged PNG; the parts are written beside it.", Required = true };
        public readonly Option<int> Tasks = new("--tasks") { Description = "Number of parts (array tasks, or Job completions).", Required = true, CustomParser = ValueArguments.WholeNumber };
        public readonly Option<SplitMode> Split = new("--split") { Description = "Tiles, Samples or Frames (see render --split).", DefaultValueFactory = _ => SplitMode.Tiles, CustomParser = ValueArguments.Choice<SplitMode> };
        public readonly Option<string?> Frames = new("--frames") { Description = "With --split frames: the frames A..B to render (default: the scene's shot); -o then names the frames (shot.png → shot.0001.png …)." };
        public readonly Option<string?> Movie = new("--movie") { Description = "With --split frames: the merge also assembles the frames into OUT.mp4 (ffmpeg where the merge runs)." };
        public readonly Option<int> Cpus = new("--cpus-per-task") { Description = "CPUs (and render threads) per task.", DefaultValueFactory = _ => 1, CustomParser = ValueArguments.WholeNumber };
        public readonly Option<string[]> Program = new("--program") { Description = "How the tasks start xprimeray, word by word (repeat for each word). Default: this program.", AllowMultipleArgumentsPerToken = false };
        public readonly Option<string?> Linear = new("--linear") { Description = "The merge also writes the linear image (.pfm or .hdr)." };
        public readonly Option<string[]> Aov = new("--aov") { Description = "The merge also writes an AOV: NAME=FILE.npy, repeatable.", AllowMultipleArgumentsPerToken = false };
        public readonly Option<ToneCurve?> Tone = new("--tonemap") { Description = "Tone curve of the merged PNG (Clamp, Reinhard, AcesFitted).", CustomParser = r => ValueArguments.Choice<ToneCurve>(r) };

        public void AddTo(Command c)
        {
            c.Arguments.Add(Scene);
            foreach (Option o in new Option[] { Output, Tasks, Split, Frames, Movie, Cpus, Program, Linear, Aov, Tone }) c.Options.Add(o);
            c.TreatUnmatchedTokensAsErrors = false;
        }

        public FarmJob Job(ParseResult parse, Func<string, string> path, IReadOnlyList<string> defaultProgram)
        {
            int tasks = parse.GetValue(Tasks), cpus = parse.GetValue(Cpus);
            if (tasks < 1) throw new UsageException($"--tasks must be at least 1 (got {tasks}).");
            if (cpus < 1) throw new UsageException($"--cpus-per-task must be at least 1 (got {cpus}).");
            SplitMode split = parse.GetValue(Split);
            string scene = parse.GetValue(Scene)!, png = parse.GetValue(Output)!;
            FrameRange? frames = split == SplitMode.Frames ? Sequence(scene, parse.GetValue(Frames)) : null;
            foreach (Option o in new Option[] { Frames, Movie })
                if (split != SplitMode.Frames && parse.GetResult(o) is { Implicit: false })
                    throw new UsageException($"{o.Name} belongs to a --split frames job; this one is split by {split.ToString().ToLowerInvariant()}: drop {o.Name} or use --split frames.");
            if (!png.EndsWith(".png", StringComparison.OrdinalIgnoreCase)) throw new UsageException($"-o '{png}' must end in .png (the merged image).");
            string[] renderArgs = parse.UnmatchedTokens.ToArray();
            CheckRenderArguments(scene, renderArgs);
            var merge = new List<string>();
            if (parse.GetValue(Linear) is { } linear) merge.AddRange(["--linear", path(linear)]);
            var files = RenderCommand.ParseAovs(parse.GetValue(Aov) ?? [], out var embedded);
            foreach (var (name, file) in files) merge.AddRange(["--aov", $"{name}={path(file)}"]);
            foreach (string name in embedded) merge.AddRange(["--aov", name]);
            // Frames tasks write every output of their frames; the merge, given the same paths, checks them in place.
            string[] taskOutputs = split == SplitMode.Frames ? [.. merge] : [];
            if (split == SplitMode.Frames && embedded.Count > 0)
                throw new UsageException($"--aov {embedded[0]} without a file is a layer of the linear image, which frames tasks write themselves: give it among the render options after the scene, with --linear FILE.exr.");
            if (parse.GetValue(Tone) is { } tone)
            {
                if (split == SplitMode.Frames) throw new UsageException("--tonemap shapes the PNGs, which frames parts write themselves: give --tonemap among the render options after the scene.");
                merge.AddRange(["--tonemap", tone.ToString()]);
            }
            if (parse.GetValue(Movie) is { } movie) merge.AddRange(["--movie", path(movie)]);
            string[] program = parse.GetValue(Program) is { Length: > 0 } p ? p : [.. defaultProgram];
            var job = new FarmJob
            {
                Program = program, ScenePath = path(scene), OutputPng = path(png), Tasks = tasks, Split = split,
                RenderArguments = [.. renderArgs, .. taskOutputs], MergeArguments = merge, CpusPerTask = cpus, Frames = frames,
            };
            CheckConfiguration(scene, job);
            return job;
        }
    }

    /// <summary>
    /// The frames of a frames job: <c>--frames A..B</c>, or the scene's whole shot read from the scene file (which must
    /// then be readable here).
    /// </summary>
    private static FrameRange Sequence(string scene, string? text)
    {
        if (text is not null) return FrameRange.Parse(text, out string? problem) ?? throw new UsageException(problem!);
        if (!File.Exists(scene))
            throw new UsageException($"--split frames needs the frames to render: give --frames A..B (the scene '{scene}' is not readable here to take its shot's frames).");
        AnimationDesc animation = SceneHost.SceneFile.SceneFileLoader.ReadAnimation(scene, SceneLoading.Options)
            ?? throw new UsageException($"--split frames gives each task whole frames of an animation, but '{scene}' has no \"animation\"; use --split tiles or --split samples.");
        return new FrameRange(animation.FirstFrame, animation.LastFrame);
    }

    /// <summary>The render options every task gets must parse as render's, and must not be ones the job sets itself.</summary>
    private static void CheckRenderArguments(string scene, string[] tokens)
    {
        foreach (string t in tokens)
            foreach (string m in Managed)
                if (t == m || t.StartsWith(m + "=", StringComparison.Ordinal) || t.StartsWith(m + ":", StringComparison.Ordinal))
                    throw new UsageException($"{m} is set by the farm job itself (or belongs to the merge); " +
                        (m is "--linear" or "--aov" or "--tonemap" ? $"give {m} to farm before the render options." : m == "--threads" ? "use --cpus-per-task." : "drop it."));
        ParseResult check = Program.BuildRoot("render").Parse(["render", scene, .. tokens]);
        if (check.Errors.Count > 0)
            throw new UsageException($"the render options after the scene do not parse as render's: {string.Join("; ", check.Errors.Select(e => e.Message))}");
    }

    /// <summary>
    /// Where the scene is readable here, resolves the tasks' configuration now, so a bad scene or setting, or more tasks
    /// than the film has rows (tiles) or samples (samples), is reported before anything is submitted.
    /// </summary>
    private static void CheckConfiguration(string scene, FarmJob job)
    {
        if (!File.Exists(scene)) return;
        ParseResult r = Program.BuildRoot("render").Parse(["render", scene, .. job.RenderArguments]);
        var request = new SceneHost.Rendering.RenderRequest
        {
            ScenePath = scene, OutputPng = job.OutputPng, Confine = r.GetValue<bool>("--confine"),
            Width = r.GetValue<int?>("--width"), Height = r.GetValue<int?>("--height"), SamplesPerPixel = r.GetValue<int?>("--spp"), Seed = r.GetValue<ulong?>("--seed"),
            Research = new RendererCore.Config.ResearchModeConfig
            {
                Enabled = r.GetValue<RendererCore.Config.ResearchPreset?>("--preset") is { } p && p != RendererCore.Config.ResearchPreset.Off
                    || r.GetValue<RendererCore.Config.IntegratorTier?>("--tier") is not null,
                Preset = r.GetValue<RendererCore.Config.ResearchPreset?>("--preset") ?? RendererCore.Config.ResearchPreset.Off,
                Tier = r.GetValue<RendererCore.Config.IntegratorTier?>("--tier"), DeterministicMode = r.GetValue<bool>("--deterministic"),
            },
            Overrides = SceneHost.Rendering.ResearchOverrideParser.Parse(r.GetValue<string[]>("--set") ?? []),
        };
        if (job.Frames is { } frames)
        {
            AnimationDesc animation = SceneHost.SceneFile.SceneFileLoader.ReadAnimation(scene, SceneLoading.Options)
                ?? throw new UsageException($"--split frames gives each task whole frames of an animation, but '{scene}' has no \"animation\"; use --split tiles or --split samples.");
            if (frames.First < animation.FirstFrame || frames.Last > animation.LastFrame)
                throw new UsageException($"--frames {frames} reaches outside the scene's frames {animation.FirstFrame}..{animation.LastFrame}.");
            if (job.Tasks > frames.Count)
                throw new UsageException($"--tasks {job.Tasks} is more than the {frames.Count} frames {frames}; at most {frames.Count} frame parts (or split each frame with --split tiles).");
        }
        var camera = SceneHost.Rendering.HeadlessRenderer.ResolveConfig(request with { Frame = job.Frames?.First }).Scene.Camera;
        if (job.Split == SplitMode.Frames) return;
        int limit = job.Split == SplitMode.Tiles ? camera.Height : Math.Max(1, camera.SamplesPerPixel);
        if (job.Tasks > limit)
            throw new UsageException(job.Split == SplitMode.Tiles
                ? $"--tasks {job.Tasks} is more than the film's {camera.Height} rows; at most {camera.Height} tile parts."
                : $"--tasks {job.Tasks} is more than the {limit} samples per pixel; at most {limit} sample parts (raise --spp or use --split tiles).");
    }

    private static void Emit(string text, string? file)
    {
        if (file is null) { Console.Out.Write(text); return; }
        OutputPathCheck.EnsureWritable(file);
        AtomicFileWriter.Write(file, s => { byte[] bytes = System.Text.Encoding.UTF8.GetBytes(text); s.Write(bytes, 0, bytes.Length); });
        Console.Error.WriteLine($"wrote {file}");
    }

    /// <summary>How the tasks start this same program: its apphost, or the dotnet host with its assembly.</summary>
    private static Command Slurm()
    {
        var shared = new Shared();
        var script = new Option<string?>("--script") { Description = "Write the submission script to FILE (default: standard output). Submit it with bash FILE." };
        var partition = new Option<string?>("--partition") { Description = "sbatch --partition for both jobs." };
        var time = new Option<string?>("--time") { Description = "sbatch --time limit of each task (e.g. 2:00:00)." };
        var extra = new Option<string[]>("--sbatch") { Description = "A further sbatch option for both jobs, e.g. --sbatch=--account=physics; repeatable.", AllowMultipleArgumentsPerToken = false };
        var command = new Command("slurm", "Write a bash script that submits a Slurm job array of the parts and the merge as a job depending on it.");
        shared.AddTo(command);
        command.Options.Add(script); command.Options.Add(partition); command.Options.Add(time); command.Options.Add(extra);
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            SceneArgument.RequireExisting(parse.GetValue(shared.Scene)!);
            FarmJob job = shared.Job(parse, Path.GetFullPath, FarmProgram.This());
            var options = new SlurmOptions { Partition = parse.GetValue(partition), TimeLimit = parse.GetValue(time), Extra = parse.GetValue(extra) ?? [] };
            Emit(SlurmScript.Write(job, options), parse.GetValue(script));
            return ExitCodes.Ok;
        }));
        return command;
    }

    private static Command Kubernetes()
    {
        var shared = new Shared();
        var manifest = new Option<string?>("--manifest") { Description = "Write the Jobs to FILE (default: standard output, for kubectl apply -f -)." };
        var image = new Option<string>("--image") { Description = "Container image with xprimeray in it.", Required = true };
        var claim = new Option<string>("--claim") { Description = "PersistentVolumeClaim shared by all pods; the scene and -o are paths inside it (under --mount).", Required = true };
        var mount = new Option<string>("--mount") { Description = "Where the claim is mounted in each container.", DefaultValueFactory = _ => "/data" };
        var parallelism = new Option<int?>("--parallelism") { Description = "Pods at once (default: all tasks).", CustomParser = r => ValueArguments.WholeNumber(r) };
        var command = new Command("k8s", "Write a Kubernetes Indexed Job of the parts and a merge Job that waits for them.");
        shared.AddTo(command);
        foreach (Option o in new Option[] { manifest, image, claim, mount, parallelism }) command.Options.Add(o);
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            string root = parse.GetValue(mount)!;
            if (!root.StartsWith('/')) throw new UsageException($"--mount '{root}' must be an absolute path inside the container.");
            string InContainer(string p) => p.StartsWith('/') ? p
                : throw new UsageException($"'{p}' must be an absolute path inside the container (under --mount {root}), where every pod sees the same file.");
            FarmJob job = shared.Job(parse, InContainer, ["xprimeray"]);
            foreach (string p in new[] { job.ScenePath, job.OutputPng })
                if (!p.StartsWith(root.TrimEnd('/') + "/", StringComparison.Ordinal))
                    throw new UsageException($"'{p}' is not under --mount {root}: only the shared claim is visible to every pod.");
            int pods = parse.GetValue(parallelism) ?? job.Tasks;
            if (pods < 1 || pods > job.Tasks) throw new UsageException($"--parallelism must be in 1..{job.Tasks} (got {pods}).");
            Emit(KubernetesJobs.Write(job, new KubernetesOptions { Image = parse.GetValue(image)!, Claim = parse.GetValue(claim)!, MountPath = root, Parallelism = pods }),
                parse.GetValue(manifest));
            return ExitCodes.Ok;
        }));
        return command;
    }
}
