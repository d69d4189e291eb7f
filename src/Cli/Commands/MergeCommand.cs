using System;
using System.CommandLine;
using System.Linq;
using XPrimeRay.SceneHost.Farm;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.Cli.Commands;

/// <summary><c>xprimeray merge PARTS… -o OUT.png</c>: joins the parts of a split render into the one-machine outputs.</summary>
internal static class MergeCommand
{
    public static Command Create()
    {
        var parts = new Argument<string[]>("parts") { Description = "The part manifests (.json) or part files (.xpart) that `render --task-index` wrote, all parts of one render.", Arity = ArgumentArity.OneOrMore };
        var output = new Option<string>("--output", "-o") { Description = "PNG to write (8-bit sRGB, as render writes it).", Required = true };
        var linear = new Option<string?>("--linear") { Description = "Also write the linear radiance as a float image (.pfm or .hdr)." };
        var aov = new Option<string[]>("--aov") { Description = "Write an AOV: NAME=FILE.npy, repeatable. Names: " + string.Join(", ", AovWriter.Names.Keys) + ".", AllowMultipleArgumentsPerToken = false };
        var exrType = new Option<string?>("--exr-precision") { Description = "half (default) or float: the precision of an .exr --linear image's R, G, B channels." };
        var tone = new Option<ToneCurve>("--tonemap") { Description = "Tone curve for the PNG: Clamp, Reinhard or AcesFitted (as render's).", DefaultValueFactory = _ => ToneCurve.AcesFitted, CustomParser = ValueArguments.Choice<ToneCurve> };
        var wait = new Option<double>("--wait") { Description = "Wait up to SECONDS for parts whose manifests are not there yet (a merge started beside its tasks).", CustomParser = r => ValueArguments.FiniteNumber(r) };
        var movie = new Option<string?>("--movie") { Description = "Frames parts (--split frames): also assemble the merged PNG frames into OUT.mp4 with ffmpeg, as render --frames --movie does." };
        var quiet = new Option<bool>("--quiet", "-q") { Description = "No summary." };
        var command = new Command("merge", "Join the parts of a split render into the files one machine would have written (identical bytes).") { parts, output, linear, aov, exrType, tone, wait, movie, quiet };
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            if (parse.GetValue(wait) < 0) throw new SceneHost.UsageException("--wait must be a number of seconds ≥ 0.");
            bool silent = parse.GetValue(quiet);
            string? ffmpeg = parse.GetValue(movie) is { } mp4 ? FrameSequence.MovieTool(mp4) : null;
            string firstManifest = PartPaths.ManifestOf((parse.GetValue(parts) ?? [""])[0]);
            // The parts are checked as one render, so the first one's manifest speaks for all: checked before merging
            // where it is already there, after the merge where --wait had to wait for it.
            SceneHost.Animation.FrameRange MovieFrames()
            {
                var first = PartManifest.Read(firstManifest);
                if (first.Split != "frames")
                    throw new SceneHost.UsageException($"--movie assembles the frames of a --split frames render; these parts are {first.Split} of one image: drop --movie.");
                var sequence = new SceneHost.Animation.FrameRange(first.SequenceFirst!.Value, first.SequenceLast!.Value);
                FrameSequence.CheckPadding(parse.GetValue(output)!, sequence);
                return sequence;
            }
            if (ffmpeg is not null && System.IO.File.Exists(firstManifest)) MovieFrames();
            var written = PartMerger.Run(new MergeRequest
            {
                Parts = parse.GetValue(parts) ?? [],
                OutputPng = parse.GetValue(output)!,
                OutputLinear = parse.GetValue(linear),
                Aovs = RenderCommand.ParseAovs(parse.GetValue(aov) ?? [], out var embedded),
                EmbeddedAovs = embedded,
                ExrSampleType = RenderCommand.ParseExrPrecision(parse.GetValue(exrType), parse.GetValue(linear)),
                ToneCurve = parse.GetValue(tone),
                WaitSeconds = parse.GetValue(wait),
                Log = silent ? null : line => Console.Error.WriteLine(line),
                EncodingOptionsGiven = new[] { ("--tonemap", (Option)tone), ("--exr-precision", exrType) }
                    .Where(o => parse.GetResult(o.Item2) is { Implicit: false }).Select(o => o.Item1).ToList(),
            });
            if (!silent) foreach (string f in written) Console.Error.WriteLine($"wrote {f}");
            if (ffmpeg is not null)
                FrameSequence.Assemble(ffmpeg, parse.GetValue(movie)!, parse.GetValue(output)!, MovieFrames(),
                    PartManifest.Read(firstManifest).FramesPerSecond!.Value, silent);
            return ExitCodes.Ok;
        }));
        return command;
    }
}
