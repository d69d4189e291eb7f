using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>
/// The core oracle of split rendering: for every tier, parts rendered separately and merged give the PNG, the PFM and all
/// ten AOVs byte for byte as one <c>render</c> of the same settings writes them. Exact equality is the only tolerance:
/// the merge copies final pixels (tiles) or repeats the film's own double additions in sample order (samples).
/// </summary>
[Collection(ConsoleCollection.Name)]
public class SplitMergeIdentityTests
{
    private static readonly string[] Settings = ["--width", "24", "--height", "15", "--spp", "3", "--seed", "11", "--threads", "2"];

    public static TheoryData<string> Scenes => new()
    {
        "luneburg",   // GRIN lens over geometry (refines a few segments)
        "eaton",      // GRIN, hundreds of curved-hit refinements
        "gordon",     // moving medium (Gordon metric)
        "kerr-disk",  // Kerr geodesics, thin disk, star field
        "wormhole",   // Morris–Thorne, two universes
        "mesh-lens",  // triangle meshes (primitive ids, barycentrics)
    };

    [Theory]
    [MemberData(nameof(Scenes))]
    public void TilesAndSamplesMergeToTheOneMachineBytes(string scene)
    {
        using var dir = new OutputFolder();
        string path = BundledScenes.Scene(scene);
        // One render's PFM and AOVs serve every split (they record no command line); each split gets its own PNG.
        var film = SplitRenderHarness.OneMachineFilm(dir, path, "all", Settings);
        foreach (int n in new[] { 1, 2, 5 })
            SplitRenderHarness.AssertSameBytes(SplitRenderHarness.OneMachine(dir, path, "tiles", n, film, Settings), SplitRenderHarness.Split(dir, path, "tiles", n, Settings), $"{scene} tiles × {n}");
        foreach (int n in new[] { 2, 3 })
            SplitRenderHarness.AssertSameBytes(SplitRenderHarness.OneMachine(dir, path, "samples", n, film, Settings), SplitRenderHarness.Split(dir, path, "samples", n, Settings), $"{scene} samples × {n}");
    }

    [Fact]
    public void LegacyPartsMergeToTheOneMachineBytes()
    {
        using var dir = new OutputFolder();
        string path = BundledScenes.Scene("kerr-disk");
        // The command line the parts record says --backend legacy, so the PNG is compared with a one-machine Legacy render;
        // its PFM and AOVs, which record nothing, equal Core's as well.
        string[] legacy = [.. Settings, "--backend", "legacy"];
        var core = SplitRenderHarness.OneMachineFilm(dir, path, "core", Settings);
        var film = SplitRenderHarness.OneMachineFilm(dir, path, "legacy", legacy);
        foreach (string mode in new[] { "tiles", "samples" })
        {
            var one = SplitRenderHarness.OneMachine(dir, path, mode, 3, film, legacy);
            var merged = SplitRenderHarness.Split(dir, path, mode, 3, legacy);
            SplitRenderHarness.AssertSameBytes(one, merged, $"legacy {mode} × 3");
            Assert.Equal(core["image.pfm"], merged["image.pfm"]);
        }
    }
}
