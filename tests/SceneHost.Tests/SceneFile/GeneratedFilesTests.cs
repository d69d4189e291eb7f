using System;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.Json;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>
/// The schema's metric definitions and the metric key tables of docs/SCENE_FORMAT.md are generated from the metric
/// parameter declarations, docs/OUTPUTS.md's tables from the AOV and termination-code declarations; the committed files
/// must equal what the generators write now. With
/// XPRIMERAY_UPDATE_GENERATED=1 the test rewrites them instead (then review and commit the diff).
/// </summary>
public class GeneratedFilesTests
{
    [Fact]
    public void SchemaMetricDefinitionsAreCurrent() => CheckOrUpdate(MetricSchemaWriter.File, MetricSchemaWriter.Refresh);

    [Fact]
    public void SceneFormatMetricTablesAreCurrent() => CheckOrUpdate(MetricDocWriter.File, MetricDocWriter.Refresh);

    [Fact]
    public void OutputTablesAreCurrent() => CheckOrUpdate(OutputDocWriter.File, OutputDocWriter.Refresh);

    /// <summary>The generated schema part is JSON in its own right and keeps the rest of the schema as it was.</summary>
    [Fact]
    public void RegeneratedSchemaParsesAndChangesOnlyTheMetricDefinitions()
    {
        string committed = File.ReadAllText(RepositoryFile(MetricSchemaWriter.File));
        string refreshed = MetricSchemaWriter.Refresh(committed);
        using var doc = JsonDocument.Parse(refreshed);
        JsonElement defs = doc.RootElement.GetProperty("$defs");
        Assert.Equal(["metric", "observer", "accretionDisk"], defs.EnumerateObject().Select(p => p.Name).TakeLast(3));
        int cut = committed.IndexOf("\n    \"metric\": {\n", StringComparison.Ordinal);
        Assert.True(cut > 0);
        Assert.Equal(committed[..cut], refreshed[..cut]);
        // Per metric type the allowed keys, e.g. no spin for Ellis, no farBackground for Kerr.
        string[] Allowed(string kind) => defs.GetProperty("metric").GetProperty("allOf").EnumerateArray()
            .First(r => r.GetProperty("if").GetProperty("properties").GetProperty("type").GetProperty("const").GetString() == kind)
            .GetProperty("then").GetProperty("propertyNames").GetProperty("enum").EnumerateArray().Select(e => e.GetString()!).ToArray();
        Assert.Contains("spin", Allowed("Kerr"));
        Assert.DoesNotContain("spin", Allowed("Ellis"));
        Assert.DoesNotContain("farBackground", Allowed("Kerr"));
        Assert.Contains("farBackground", Allowed("Interstellar"));
    }

    private static void CheckOrUpdate(string relative, Func<string, string> refresh)
    {
        string path = RepositoryFile(relative);
        string committed = File.ReadAllText(path);
        string generated = refresh(committed);
        if (generated == committed) return;
        if (Environment.GetEnvironmentVariable("XPRIMERAY_UPDATE_GENERATED") == "1")
        {
            File.WriteAllText(path, generated);
            return;
        }
        Assert.Fail($"{relative} is stale: its generated part differs from the declarations it is generated from.\n{Diff(committed, generated)}\n"
            + $"Refresh it from the repository root with:\n  {GeneratedText.RefreshCommand}");
    }

    /// <summary>The lines between the common head and tail of the two texts, committed (−) and generated (+).</summary>
    private static string Diff(string committed, string generated)
    {
        string[] a = committed.Split('\n'), b = generated.Split('\n');
        int head = 0;
        while (head < a.Length && head < b.Length && a[head] == b[head]) head++;
        int tail = 0;
        while (tail < a.Length - head && tail < b.Length - head && a[^(tail + 1)] == b[^(tail + 1)]) tail++;
        var s = new StringBuilder($"first difference at line {head + 1}:\n");
        foreach (string line in a[head..^tail].Take(40)) s.Append("- ").Append(line).Append('\n');
        foreach (string line in b[head..^tail].Take(40)) s.Append("+ ").Append(line).Append('\n');
        return s.ToString();
    }
}
