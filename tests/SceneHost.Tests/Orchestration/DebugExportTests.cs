using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Orchestration;

public class DebugExportTests
{
    private static readonly (int, int)[] Pixels = [(16, 15), (2, 1), (20, 8)];

    private static RenderOutcome Render(TempDirectory dir, string polylines, double? budget = null) => HeadlessRenderer.Run(new RenderRequest
    {
        ScenePath = OrchestrationFiles.WriteScene(dir, spp: 2),
        OutputPng = dir.File("out.png"),
        OverlayPng = dir.File("overlay.png"),
        Polylines = dir.File(polylines),
        DebugPixels = Pixels,
        Threads = 2,
        TimeBudgetSeconds = budget,
    });

    [Theory]
    [InlineData(null)]
    [InlineData(600.0)]
    public void JsonPolylinesStartAtTheCameraAndEndAtTheHit(double? budget)
    {
        using var dir = new TempDirectory();
        RenderOutcome o = Render(dir, "rays.json", budget);
        using var doc = JsonDocument.Parse(File.ReadAllBytes(dir.File("rays.json")));
        JsonElement[] rays = doc.RootElement.GetProperty("rays").EnumerateArray().ToArray();
        // Sorted by row, then column; one ray (sample 0) per watched pixel.
        Assert.Equal([(2, 1), (20, 8), (16, 15)], rays.Select(r => (r.GetProperty("x").GetInt32(), r.GetProperty("y").GetInt32())));
        int hits = 0;
        foreach (JsonElement r in rays)
        {
            double[][] points = r.GetProperty("points").EnumerateArray().Select(p => p.EnumerateArray().Select(c => c.GetDouble()).ToArray()).ToArray();
            Assert.True(points.Length >= 2);
            Assert.Equal(points.Length - 1, r.GetProperty("radius_bounds").GetArrayLength());
            Assert.Equal(OrchestrationFiles.CameraPosition, points[0]); // a pinhole's rays all start at its position
            int x = r.GetProperty("x").GetInt32(), y = r.GetProperty("y").GetInt32();
            bool filmHit = o.Film.Termination[y * o.Film.Width + x] == (byte)RendererCore.Transport.TerminationCode.Hit;
            JsonElement hit = r.GetProperty("hit");
            Assert.Equal(filmHit, hit.ValueKind == JsonValueKind.Object);
            if (!filmHit) continue;
            hits++;
            double[] position = hit.GetProperty("position").EnumerateArray().Select(c => c.GetDouble()).ToArray();
            Assert.Equal(position, points[^1]); // the chain is cut at the hit
            // The path length to the hit (HitDistance AOV) is at least the straight distance from the camera.
            double straight = Math.Sqrt(position.Zip(points[0], (a, b) => (a - b) * (a - b)).Sum());
            Assert.True(o.Film.HitDistance[y * o.Film.Width + x] >= straight * (1 - 1e-6));
        }
        Assert.InRange(hits, 1, 2); // pixel (2, 1) looks at the sky; the lower two see the floor or the ball

        LinearRgbImage overlay = ImageLoader.Load(dir.File("overlay.png"));
        LinearRgbImage plain = ImageLoader.Load(dir.File("out.png"));
        Assert.Equal((plain.Width, plain.Height), (overlay.Width, overlay.Height));
        Assert.NotEqual(plain.Pixels, overlay.Pixels); // the rays are drawn on it
    }

    [Fact]
    public void ObjHasOnePolylinePerRayAndOneMorePerHitNormal()
    {
        using var dir = new TempDirectory();
        RenderOutcome o = Render(dir, "rays.obj");
        string[] lines = File.ReadAllLines(dir.File("rays.obj"));
        string[] objects = lines.Where(l => l.StartsWith("o ", StringComparison.Ordinal)).ToArray();
        Assert.Equal(["o ray_2_1", "o ray_20_8", "o ray_16_15"], objects);
        int hits = Pixels.Count(p => o.Film.Termination[p.Item2 * o.Film.Width + p.Item1] == (byte)RendererCore.Transport.TerminationCode.Hit);
        string[] polylines = lines.Where(l => l.StartsWith("l ", StringComparison.Ordinal)).ToArray();
        Assert.Equal(objects.Length + hits, polylines.Length);
        int vertices = lines.Count(l => l.StartsWith("v ", StringComparison.Ordinal));
        // Every index is a valid 1-based vertex, and the vertices are used once each, in order.
        int[] indices = polylines.SelectMany(l => l[2..].Split(' ').Select(int.Parse)).ToArray();
        Assert.Equal(Enumerable.Range(1, vertices), indices);
        // The first vertex of each ray object is the camera position.
        int firstRayVertex = Array.FindIndex(lines, l => l.StartsWith("v ", StringComparison.Ordinal));
        double[] v0 = lines[firstRayVertex][2..].Split(' ').Select(s => double.Parse(s, System.Globalization.CultureInfo.InvariantCulture)).ToArray();
        Assert.Equal(OrchestrationFiles.CameraPosition, v0);
    }

    [Fact]
    public void ADebugPixelOutsideTheFilmIsAUsageErrorAndWritesNothing()
    {
        using var dir = new TempDirectory();
        string scene = OrchestrationFiles.WriteScene(dir, spp: 1);
        var e = Assert.Throws<UsageException>(() => HeadlessRenderer.Run(new RenderRequest
        {
            ScenePath = scene,
            OutputPng = dir.File("out.png"),
            OverlayPng = dir.File("overlay.png"),
            Polylines = dir.File("rays.json"),
            StatsJson = dir.File("stats.json"),
            DebugPixels = [(3, 3), (OrchestrationFiles.Width, 0)],
        }));
        Assert.Contains($"{OrchestrationFiles.Width},0", e.Message);
        Assert.Equal(["scene.json"], dir.Entries());
    }
}
