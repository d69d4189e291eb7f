using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>Keeps the loader's key tables, the JSON Schema and docs/SCENE_FORMAT.md describing the same format.</summary>
public class SceneFileSchemaSyncTests
{
    private static JsonDocument Schema() =>
        JsonDocument.Parse(File.ReadAllText(RepositoryFile("schema/xprimeray-scene-1.schema.json")));

    [Fact]
    public void SchemaIsStrictJsonForDraft202012()
    {
        using JsonDocument schema = Schema();
        Assert.Equal("https://json-schema.org/draft/2020-12/schema", schema.RootElement.GetProperty("$schema").GetString());
        Assert.Equal(SceneFileLoader.SupportedFormat, schema.RootElement.GetProperty("properties").GetProperty("format").GetProperty("const").GetString());
    }

    [Fact]
    public void SchemaPropertiesEqualTheLoaderKeyTables()
    {
        using JsonDocument schema = Schema();
        var fromSchema = new Dictionary<string, string[]> { ["scene"] = Keys(schema.RootElement) };
        foreach (JsonProperty def in schema.RootElement.GetProperty("$defs").EnumerateObject())
            if (def.Value.TryGetProperty("properties", out _)) fromSchema[def.Name] = Keys(def.Value);

        Assert.Equal(SceneFileKeys.Tables.Keys.Order(), fromSchema.Keys.Order());
        foreach ((string table, IReadOnlyList<string> keys) in SceneFileKeys.Tables)
            Assert.True(keys.Order().SequenceEqual(fromSchema[table].Order()),
                $"table '{table}': loader [{string.Join(", ", keys.Order())}] vs schema [{string.Join(", ", fromSchema[table].Order())}]");
    }

    [Fact]
    public void EveryKeyIsDocumented()
    {
        string doc = File.ReadAllText(RepositoryFile("docs/SCENE_FORMAT.md"));
        string[] missing = SceneFileKeys.Tables.Values.SelectMany(k => k).Distinct().Where(k => !doc.Contains($"`{k}`")).ToArray();
        Assert.Empty(missing);
    }

    [Fact]
    public void DocumentedExampleLoads()
    {
        string doc = File.ReadAllText(RepositoryFile("docs/SCENE_FORMAT.md"));
        Match example = Regex.Match(doc, "## Example\\s+```jsonc\\n(?<json>.*?)```", RegexOptions.Singleline);
        Assert.True(example.Success, "docs/SCENE_FORMAT.md needs a ```jsonc block under '## Example'");
        SceneDescription s = Load(example.Groups["json"].Value);
        Assert.Equal(3, s.Fields.Count);
        Assert.Equal(4, s.Primitives.Count);
    }

    private static string[] Keys(JsonElement objectSchema) =>
        objectSchema.GetProperty("properties").EnumerateObject().Select(p => p.Name).ToArray();
}
