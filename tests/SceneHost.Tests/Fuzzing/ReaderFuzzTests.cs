using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Meshes;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Fuzzing;

/// <summary>
/// Seeded, bounded fuzzing of every reader: mutated scene files (then rendered at 4 × 3 when they load), OBJ with its MTL,
/// glTF, GLB and .tscn. Every input must be either accepted or refused with one of the documented exception types (the
/// ones the CLI reports as bad input, exit 2), within a per-input deadline, and leave nothing behind but what it wrote.
/// A failure names the seed and the input's number, so it reproduces exactly.
/// </summary>
[Collection(ConsoleCollection.Name)] // runs alone: its deadlines must not be eaten by parallel tests
public class ReaderFuzzTests
{
    /// <summary>The suite's seed; XPRIMERAY_FUZZ_SEED picks another and XPRIMERAY_FUZZ_SCALE multiplies the input counts, for longer runs by hand.</summary>
    private static readonly int Seed = int.TryParse(Environment.GetEnvironmentVariable("XPRIMERAY_FUZZ_SEED"), out int s) ? s : 17;
    private static readonly int Scale = int.TryParse(Environment.GetEnvironmentVariable("XPRIMERAY_FUZZ_SCALE"), out int k) && k > 0 ? k : 1;
    /// <summary>Per-input deadline for loading; a render gets <see cref="RenderSeconds"/> before it is cancelled, then this again.</summary>
    private static readonly TimeSpan Deadline = TimeSpan.FromSeconds(10);
    private const double RenderSeconds = 1;

    /// <summary>Bad input as the CLI reports it (ErrorReporting: exit 2 or 3); anything else is a crash.</summary>
    private static readonly Type[] Documented =
    [
        typeof(SceneFileException), typeof(MeshImportException), typeof(ImageLoadException), typeof(UsageException),
        typeof(ExpressionException), typeof(SnapshotBuildException), typeof(ConfigRefusedException), typeof(OutputException),
    ];

    [Fact]
    public void SceneFiles() => Fuzz("scene", 160, Seed, [("scene.json", Text(SmallScene.Text)), ("mesh-lens.json", Bundled("mesh-lens.json")),
        ("gordon.json", Bundled("gordon-flow.json")), ("kerr.json", Bundled("kerr-disk.json")), ("expr.json", Bundled("sphere-expression.json"))],
        companions: [("meshes/torus.obj", Bundled("meshes/torus.obj")), ("meshes/torus.mtl", Bundled("meshes/torus.mtl"))],
        load: path => LoadAndRender(path));

    [Fact]
    public void ObjAndMtlFiles() => Fuzz("obj", 120, Seed + 1, [("cube.obj", Fixture("cube.obj")), ("cube.mtl", Fixture("cube.mtl")), ("polygons.obj", Fixture("polygons.obj"))],
        companions: [("cube.obj", Fixture("cube.obj")), ("cube.mtl", Fixture("cube.mtl")), ("tex2x2.png", Fixture("tex2x2.png"))],
        load: path => MeshImporter.Import(path.EndsWith(".mtl") ? Path.ChangeExtension(path, ".obj") : path));

    [Fact]
    public void GltfAndGlbFiles() => Fuzz("gltf", 120, Seed + 2, [("quad.gltf", Fixture("quad.gltf")), ("quad.glb", Fixture("quad.glb")), ("cube.gltf", Fixture("cube.gltf")),
        ("torus.glb", Repo("godot/models/torus.glb"))], // cube and torus take the fast reader, the textured quads SharpGLTF
        companions: [("cube.bin", Fixture("cube.bin")), ("tex2x2.png", Fixture("tex2x2.png"))],
        load: path => MeshImporter.Import(path));

    [Fact]
    public void TscnFiles() => Fuzz("tscn", 120, Seed + 3, [("main.tscn", Repo("godot/main.tscn")), ("blackhole.tscn", Repo("godot/blackhole.tscn"))],
        companions: [],
        load: path => HeadlessRenderer.LoadScene(path, null));

    private static byte[] Text(string s) => System.Text.Encoding.UTF8.GetBytes(s);
    private static byte[] Bundled(string name) => File.ReadAllBytes(Path.Combine(BundledScenes.Folder, name));
    private static byte[] Fixture(string name) => File.ReadAllBytes(Meshes.MeshFixtures.Path(name));
    private static byte[] Repo(string relative) => File.ReadAllBytes(SceneFileTestSupport.RepositoryFile(relative));

    private static void LoadAndRender(string path)
    {
        SceneLoading.Load(path);
        string png = Path.Combine(Path.GetDirectoryName(path)!, "out.png");
        using var cancel = new CancellationTokenSource(TimeSpan.FromSeconds(RenderSeconds));
        HeadlessRenderer.Run(new RenderRequest { ScenePath = path, OutputPng = png, Width = 4, Height = 3, SamplesPerPixel = 1, Threads = 1 },
            null, cancel.Token);
    }

    private static void Fuzz(string kind, int count, int seed, (string Name, byte[] Bytes)[] seeds, (string Name, byte[] Bytes)[] companions, Action<string> load)
    {
        var mutator = new ByteMutator(seed);
        var failures = new List<string>();
        using var root = new TempDirectory();
        count *= Scale;
        for (int i = 0; i < count && failures.Count < 5; i++)
        {
            var (name, original) = seeds[i % seeds.Length];
            byte[] input = mutator.Mutate(original);
            string dir = Path.Combine(root.Path, $"{kind}{i}");
            Directory.CreateDirectory(dir);
            foreach (var (c, bytes) in companions)
            {
                Directory.CreateDirectory(Path.GetDirectoryName(Path.Combine(dir, c))!);
                File.WriteAllBytes(Path.Combine(dir, c), bytes);
            }
            string path = Path.Combine(dir, name);
            File.WriteAllBytes(path, input);
            string[] before = Entries(dir);

            var task = Task.Run(() => Record.Exception(() => load(path)));
            string where = $"{kind} input {i} (seed {seed}, mutant of {name}, kept as {Keep(input, $"{kind}-{seed}-{i}-{name}")})";
            int failed = failures.Count;
            if (!task.Wait(Deadline + TimeSpan.FromSeconds(RenderSeconds))) failures.Add($"{where}: no answer within {Deadline.TotalSeconds} s");
            else if (task.Result is { } e && !Documented.Contains(e.GetType())) failures.Add($"{where}: {e.GetType().Name}: {e.Message}\n{e.StackTrace}");
            string[] after = Entries(dir).Where(f => f != "out.png").ToArray();
            if (task.IsCompleted && !after.SequenceEqual(before)) failures.Add($"{where}: left {string.Join(", ", after.Except(before))}");
            if (failures.Count > failed) Save(Keep(input, $"{kind}-{seed}-{i}-{name}"), input);
        }
        Assert.True(failures.Count == 0, string.Join("\n\n", failures));
    }

    /// <summary>Where a failing input is saved for reproduction (only failures are kept).</summary>
    private static string Keep(byte[] input, string name) => Path.Combine(Path.GetTempPath(), "xprimeray-fuzz", name);

    private static void Save(string where, byte[] input)
    {
        Directory.CreateDirectory(Path.GetDirectoryName(where)!);
        File.WriteAllBytes(where, input);
    }

    private static string[] Entries(string dir) =>
        Directory.GetFileSystemEntries(dir, "*", SearchOption.AllDirectories).Select(p => Path.GetRelativePath(dir, p)).OrderBy(p => p, StringComparer.Ordinal).ToArray();
}
