using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Architecture;

/// <summary>
/// RendererCore's folders are layers: a folder names only folders below it. The order is docs/ARCHITECTURE.md's
/// "Layers" list, bottom first; the assembly's own references (signatures and method bodies) are checked against it.
/// </summary>
public sealed class LayerOrderTests
{
    /// <summary>Bottom first. Keep in step with docs/ARCHITECTURE.md ("Layers").</summary>
    public static readonly string[] Layers =
    [
        "Common",
        "Telemetry",
        "Integrators",
        "Optics",
        "Sampling",
        "Accel",
        "Accel.Mesh",
        "Fields.Expressions",
        "Fields",
        "Relativity.Tensors",
        "Scene",
        "Scene.MetricParameters",
        "Geometry.Primitives",
        "Snapshot",
        "Transport",
        "Transport.Grin",
        "Transport.AnalyticBend",
        "Relativity.Metrics",
        "Relativity.Charts",
        "CameraModel",
        "Relativity.Disk",
        "Relativity.Geodesics",
        "Relativity.Gordon",
        "Relativity.Wormholes",
        "Tiers",
        "Geometry",
        "Film.Relativistic",
        "Film.Footprints",
        "Film",
        "Scheduler",
        "RenderBackends",
        "Config",
    ];

    private static readonly Dictionary<(string From, string To), string> Edges =
        NamespaceDependencies.Edges(typeof(Double3).Assembly);

    [Fact]
    public void NoFolderNamesAFolderAboveIt()
    {
        var rank = Layers.Select((name, i) => (name, i)).ToDictionary(p => p.name, p => p.i);
        var upward = Edges
            .Where(e => rank.ContainsKey(e.Key.From) && rank.ContainsKey(e.Key.To) && rank[e.Key.To] > rank[e.Key.From])
            .Select(e => $"{e.Key.From} names {e.Key.To} above it: {e.Value}")
            .OrderBy(s => s, StringComparer.Ordinal)
            .ToList();
        Assert.True(upward.Count == 0, "Upward references (move the type down, or the user up):\n" + string.Join("\n", upward));
    }

    [Fact]
    public void EveryFolderHasAPlaceInTheOrder()
    {
        var folders = typeof(Double3).Assembly.GetTypes()
            .Select(NamespaceDependencies.FolderOf).OfType<string>().Distinct();
        var unplaced = folders.Where(f => !Layers.Contains(f)).OrderBy(f => f, StringComparer.Ordinal).ToList();
        Assert.True(unplaced.Count == 0, "Folders missing from LayerOrderTests.Layers and ARCHITECTURE.md: " + string.Join(", ", unplaced));
    }

    [Fact]
    public void TheScannerSeesBodiesAsWellAsSignatures()
    {
        // FieldVolumes.Of reads SceneSnapshot only inside its parameter list, TransportSelector builds GeodesicTransport
        // only inside method bodies: both edges must be found, or the layer test above would pass vacuously.
        Assert.Contains(("Transport", "Snapshot"), Edges.Keys);
        Assert.Contains(("Tiers", "Relativity.Geodesics"), Edges.Keys);
    }

    [Fact]
    public void TheDocumentedOrderMatchesTheTest()
    {
        string doc = System.IO.File.ReadAllText(System.IO.Path.Combine(RepoRoot(), "docs", "ARCHITECTURE.md"));
        int start = doc.IndexOf("## Layers", StringComparison.Ordinal);
        Assert.True(start >= 0, "docs/ARCHITECTURE.md has no \"## Layers\" section");
        int end = doc.IndexOf("\n## ", start + 1, StringComparison.Ordinal);
        string section = doc.Substring(start, (end < 0 ? doc.Length : end) - start);
        string[] listed = System.Text.RegularExpressions.Regex.Matches(section, @"^\d+\. `([A-Za-z.]+)`", System.Text.RegularExpressions.RegexOptions.Multiline)
            .Select(m => m.Groups[1].Value).ToArray();
        Assert.Equal(Layers, listed);
    }

    private static string RepoRoot()
    {
        var dir = new System.IO.DirectoryInfo(AppContext.BaseDirectory);
        while (dir is not null && !System.IO.File.Exists(System.IO.Path.Combine(dir.FullName, "xPRIMEray.slnx"))) dir = dir.Parent;
        return dir?.FullName ?? throw new InvalidOperationException("repository root not found above " + AppContext.BaseDirectory);
    }
}
