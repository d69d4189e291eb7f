using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>
/// Renders a scene once on "one machine" (plain <c>render</c>) and as N parts merged, through the real command line, and
/// returns every file each wrote: the PNG, the PFM and all AOVs, so a test compares them byte for byte.
/// </summary>
internal static class SplitRenderHarness
{
    /// <summary>
    /// The outputs by kind (png, pfm, one entry per AOV name) of one <c>render</c>. The PNG records the command line
    /// (Provenance), and a part records its own less the split options, so the one-machine PNG comes from the command the
    /// parts run (same -o, no --linear/--aov); the PFM and NPY files, which carry no provenance, from a second render.
    /// </summary>
    public static Dictionary<string, byte[]> OneMachine(OutputFolder dir, string scene, string mode, int count, params string[] settings) =>
        OneMachine(dir, scene, mode, count, OneMachineFilm(dir, scene, $"{mode}-{count}", settings), settings);

    /// <summary>
    /// The PFM and AOVs of one <c>render</c> (and its PNG, which a caller comparing with parts replaces): they carry no
    /// provenance, so one such render serves every split of the same settings.
    /// </summary>
    public static Dictionary<string, byte[]> OneMachineFilm(OutputFolder dir, string scene, string tag, params string[] settings)
    {
        string sub = Directory.CreateDirectory(Path.Combine(dir.Path, $"one-{tag}")).FullName;
        CliResult r = CliRunner.Run(["render", scene, .. Outputs(sub), .. settings, "-q"]);
        Assert.True(r.ExitCode == 0, r.ToString());
        return Read(sub);
    }

    /// <summary><paramref name="film"/> (from <see cref="OneMachineFilm"/> of the same settings) with the PNG of the command the parts of this split record.</summary>
    public static Dictionary<string, byte[]> OneMachine(OutputFolder dir, string scene, string mode, int count, IReadOnlyDictionary<string, byte[]> film, params string[] settings)
    {
        var files = new Dictionary<string, byte[]>(film);
        string parts = Directory.CreateDirectory(Path.Combine(dir.Path, $"parts-{mode}-{count}")).FullName;
        string png = Path.Combine(parts, "shot.png");
        CliResult p = CliRunner.Run(["render", scene, "-o", png, .. settings, "-q"]);
        Assert.True(p.ExitCode == 0, p.ToString());
        files["image.png"] = File.ReadAllBytes(png);
        File.Delete(png);
        return files;
    }

    /// <summary>Renders parts 0..count-1 with <c>--split mode</c>, merges them and returns the merged outputs.</summary>
    public static Dictionary<string, byte[]> Split(OutputFolder dir, string scene, string mode, int count, params string[] settings)
    {
        string parts = Directory.CreateDirectory(Path.Combine(dir.Path, $"parts-{mode}-{count}")).FullName;
        for (int i = 0; i < count; i++)
        {
            CliResult r = CliRunner.Run(["render", scene, "-o", Path.Combine(parts, "shot.png"), "--split", mode, "--task-index", $"{i}", "--task-count", $"{count}", .. settings, "-q"]);
            Assert.True(r.ExitCode == 0, r.ToString());
        }
        string merged = Directory.CreateDirectory(Path.Combine(dir.Path, $"merged-{mode}-{count}")).FullName;
        CliResult m = CliRunner.Run(["merge", .. Directory.GetFiles(parts, "*.json"), .. Outputs(merged), "-q"]);
        Assert.True(m.ExitCode == 0, m.ToString());
        return Read(merged);
    }

    /// <summary>Asserts that every output is present in both sets and identical, naming the first that is not.</summary>
    public static void AssertSameBytes(Dictionary<string, byte[]> expected, Dictionary<string, byte[]> actual, string what)
    {
        Assert.Equal(expected.Keys.Order(), actual.Keys.Order());
        foreach (var (name, bytes) in expected)
            Assert.True(bytes.AsSpan().SequenceEqual(actual[name]), $"{what}: {name} differs from the one-machine render");
    }

    private static string[] Outputs(string folder) =>
        ["-o", Path.Combine(folder, "image.png"), "--linear", Path.Combine(folder, "image.pfm"),
         .. AovWriter.Names.Keys.SelectMany(n => new[] { "--aov", $"{n}={Path.Combine(folder, n + ".npy")}" })];

    private static Dictionary<string, byte[]> Read(string folder) =>
        Directory.GetFiles(folder).ToDictionary(f => Path.GetFileName(f), File.ReadAllBytes);
}
