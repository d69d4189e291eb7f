using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Globalization;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Benchmarking;

namespace XPrimeRay.Cli.Commands;

/// <summary><c>xprimeray bench [SCENE.json…]</c>: steps/s per core, rays/s, ms per frame and hot-path allocations.</summary>
internal static class BenchCommand
{
    public static Command Create()
    {
        var scenes = new Argument<string[]>("scenes") { Description = "Scene files (default: every bundled scene).", Arity = ArgumentArity.ZeroOrMore };
        var width = new Option<int>("--width") { Description = "Film width for the benchmark.", DefaultValueFactory = _ => 320, CustomParser = ValueArguments.WholeNumber };
        var height = new Option<int>("--height") { Description = "Film height for the benchmark.", DefaultValueFactory = _ => 180, CustomParser = ValueArguments.WholeNumber };
        var threads = new Option<int>("--threads") { Description = "Threads for the all-threads run.", DefaultValueFactory = _ => Environment.ProcessorCount, CustomParser = ValueArguments.WholeNumber };
        var repeats = new Option<int>("--repeats") { Description = "Timed runs per scene (best is reported).", DefaultValueFactory = _ => 3, CustomParser = ValueArguments.WholeNumber };
        var backend = new Option<string>("--backend") { Description = "core (the table below) or gpu (CPU and GPU side by side: ms/frame, Mrays/s, ns per photon-step).", DefaultValueFactory = _ => "core" };
        var command = new Command("bench", "Measure rendering speed and hot-path allocations of scenes.") { scenes, width, height, threads, repeats, backend };
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            IReadOnlyList<string> list = parse.GetValue(scenes) is { Length: > 0 } given ? given : QuickBench.BundledScenes();
            if (list.Count == 0) throw new UsageException("no scenes to benchmark: name scene files or reinstall the bundled scenes/ folder.");
            int w = parse.GetValue(width), h = parse.GetValue(height), t = parse.GetValue(threads), n = parse.GetValue(repeats);
            if (w < 1 || h < 1 || t < 1 || n < 1) throw new UsageException("--width, --height, --threads and --repeats must be at least 1.");
            var inv = CultureInfo.InvariantCulture;
            string which = parse.GetValue(backend)!.Trim().ToLowerInvariant();
            if (which == "gpu") return GpuBench.Print(list, w, h, t, n);
            if (which != "core") throw new UsageException($"bench --backend '{which}': use core or gpu.");
            Console.WriteLine(string.Create(inv, $"{Environment.ProcessorCount} logical cores, .NET {Environment.Version}, {w}x{h}, 1 spp, best of {n}"));
            Console.WriteLine("scene                      ms/frame(1t)  ms/frame(Nt)  rays/s(Nt)   steps/s/core   steps/ray  bytes/ray");
            foreach (string scene in list)
            {
                BenchResult r = QuickBench.Run(scene, w, h, t, n);
                Console.WriteLine(string.Create(inv,
                    $"{r.Scene,-26} {r.MsPerFrameOneThread,12:F1}  {r.MsPerFrameAllThreads,12:F1}  {r.RaysPerSecondAllThreads,10:E3}  {r.StepsPerSecondPerCore,13:E3}  {(double)r.Steps / r.Rays,9:F1}  {r.AllocatedBytesPerRay,9:F2}"));
            }
            return ExitCodes.Ok;
        }));
        return command;
    }
}
