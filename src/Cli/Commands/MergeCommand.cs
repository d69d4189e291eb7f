using System;
using System.CommandLine;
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
        var quiet = new Option<bool>("--quiet", "-q") { Description = "No summary." };
        var command = new Command("merge", "Join the parts of a split render into the files one machine would have written (identical bytes).") { parts, output, linear, aov, exrType, tone, wait, quiet };
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            if (parse.GetValue(wait) < 0) throw new SceneHost.UsageException("--wait must be a number of seconds ≥ 0.");
            bool silent = parse.GetValue(quiet);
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
            });
            if (!silent) foreach (string f in written) Console.Error.WriteLine($"wrote {f}");
            return ExitCodes.Ok;
        }));
        return command;
    }
}
