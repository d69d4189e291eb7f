using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using Godot;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using XPrimeRay.SceneHost.Godot;
using Xunit;
using static XPrimeRay.GodotAdapter.Tests.NodeTree;

namespace XPrimeRay.GodotAdapter.Tests.NodeReference;

/// <summary>
/// docs/GODOT_NODES.md is generated from the addon's scripts and must equal what <see cref="NodeReferencePage"/> writes
/// now; with XPRIMERAY_UPDATE_GENERATED=1 the test rewrites it instead (then review and commit the diff). The other
/// tests keep the generator honest: it sees every member reflection sees, every export is explained, and the defaults
/// it prints are the ones the scene mapping assumes for a property a .tscn leaves out.
/// </summary>
public class NodeReferenceTests
{
    private static readonly IReadOnlyList<AddonScript> Scripts = AddonScript.All();

    [Fact]
    public void ThePageIsCurrent()
    {
        string path = Repository.File(NodeReferencePage.File);
        string generated = NodeReferencePage.Write(Scripts);
        string committed = File.Exists(path) ? File.ReadAllText(path) : "";
        if (generated == committed) return;
        if (System.Environment.GetEnvironmentVariable("XPRIMERAY_UPDATE_GENERATED") == "1")
        {
            File.WriteAllText(path, generated);
            return;
        }
        string[] a = committed.Split('\n'), b = generated.Split('\n');
        int first = Enumerable.Range(0, Math.Min(a.Length, b.Length)).FirstOrDefault(i => a[i] != b[i], Math.Min(a.Length, b.Length));
        Assert.Fail($"{NodeReferencePage.File} is stale: it differs from the addon's scripts from line {first + 1}:\n"
            + $"  committed: {(first < a.Length ? a[first] : "(end)")}\n  generated: {(first < b.Length ? b[first] : "(end)")}\n"
            + $"Refresh it from the repository root with:\n  {NodeReferencePage.RefreshCommand}");
    }

    [Fact]
    public void ThePageCoversEveryScriptAndEveryScriptClass()
    {
        Assert.Equal(NodeReferencePage.Order.OrderBy(n => n, StringComparer.Ordinal), Scripts.Select(s => s.ClassName).OrderBy(n => n, StringComparer.Ordinal));
        string[] classes = NodeReferencePage.Addon.GetTypes().Where(t => t.Namespace == "XPrimeRay.Addon" && typeof(GodotObject).IsAssignableFrom(t)).Select(t => t.Name).ToArray();
        Assert.Subset(NodeReferencePage.Order.ToHashSet(), classes.ToHashSet());
        // Only the editor plugin is compiled out here (it needs TOOLS and GodotSharpEditor); the demo's build compiles it.
        Assert.Equal(["XPrimeRayPlugin"], NodeReferencePage.Order.Except(classes));
    }

    [Fact]
    public void TheScriptReaderFindsEveryMemberReflectionFinds()
    {
        foreach (AddonScript script in Scripts)
        {
            if (NodeReferencePage.TypeOf(script) is not { } type) continue;
            const BindingFlags Declared = BindingFlags.Public | BindingFlags.Instance | BindingFlags.Static | BindingFlags.DeclaredOnly;
            string[] exports = type.GetProperties(Declared).Where(p => p.GetCustomAttribute<ExportAttribute>() is not null).Select(p => p.Name).ToArray();
            Assert.True(exports.SequenceEqual(script.Exports.Select(e => e.Name)), $"{script.File}: exports {string.Join(", ", exports)} but the reader found {string.Join(", ", script.Exports.Select(e => e.Name))}");
            string[] api = type.GetMembers(Declared)
                .Where(m => m switch
                {
                    PropertyInfo p => p.GetCustomAttribute<ExportAttribute>() is null,
                    MethodInfo method => !method.IsSpecialName && method.GetBaseDefinition() == method,
                    FieldInfo => true,
                    _ => false,
                })
                .Select(m => m.Name).OrderBy(n => n, StringComparer.Ordinal).ToArray();
            string[] read = script.Members.Where(m => !m.Export).Select(m => m.Name).OrderBy(n => n, StringComparer.Ordinal).ToArray();
            Assert.True(api.SequenceEqual(read), $"{script.File}: public members {string.Join(", ", api)} but the reader found {string.Join(", ", read)}");
        }
    }

    [Fact]
    public void EveryNodeAndMemberSaysWhatItIsAndEveryNumberItsUnit()
    {
        var missing = new List<string>();
        foreach (AddonScript script in Scripts)
        {
            if (script.Summary.Length == 0) missing.Add($"{script.File}: the class has no <summary>");
            Type? type = NodeReferencePage.TypeOf(script);
            foreach (ScriptMember m in script.Members)
            {
                // A metric parameter's meaning is declared in the metric parameter table; the node's summary may only add to it.
                bool tabled = script.ClassName == AddonNames.MetricSource3D && AddonNames.Metric.ParameterOf(m.Name) is not null;
                if (m.Summary.Length == 0 && !tabled) missing.Add($"{script.File}:{m.Line}: {m.Name} has no <summary>");
                Type? t = m.Export ? type?.GetProperty(m.Name)?.PropertyType : null;
                if (t is not null && (t == typeof(double) || t == typeof(float) || t == typeof(int) || t == typeof(long) || t == typeof(Vector3)) && m.Unit is null)
                    missing.Add($"{script.File}:{m.Line}: {m.Name} is a number without a <value> (its unit; '—' when it has none)");
            }
        }
        Assert.True(missing.Count == 0, string.Join("\n", missing));
    }

    [Fact]
    public void MetricExportsStartAtTheirSceneFileDefaults()
    {
        AddonScript script = Scripts.Single(s => s.ClassName == AddonNames.MetricSource3D);
        Type type = NodeReferencePage.TypeOf(script)!;
        int checkedCount = 0;
        foreach (ScriptMember m in script.Exports)
        {
            if (AddonNames.Metric.ParameterOf(m.Name) is not { } p) continue;
            object? start = ExportDefault.Of(type, type.GetProperty(m.Name)!, m.Initializer, $"{script.File}:{m.Line}");
            MetricValue d = p.Default;
            switch (p.Type)
            {
                case MetricValueType.Number: Assert.Equal(d.Number, (double)start!); break;
                case MetricValueType.WholeNumber: Assert.Equal(d.WholeNumber, (int)start!); break;
                case MetricValueType.Boolean: Assert.Equal(d.Boolean, (bool)start!); break;
                case MetricValueType.Choice: Assert.Equal(d.Name, start!.ToString(), StringComparer.OrdinalIgnoreCase); break;
                // The export is a single-precision Color: the scene default rounded to float.
                case MetricValueType.Color: Assert.Equal(new Color((float)d.Color.X, (float)d.Color.Y, (float)d.Color.Z), (Color)start!); break;
                default: Assert.Equal(string.Join(";", d.Formulas), (string)start!); break;
            }
            checkedCount++;
        }
        Assert.Equal(MetricParameterTable.All.Count, checkedCount);
    }

    /// <summary>
    /// A live node reads every export; a .tscn stores none at its default. The defaults the page prints, handed to the
    /// mapping as the live reader hands them, must describe the same scene as the node with no properties at all.
    /// </summary>
    [Theory]
    [InlineData(false)]
    [InlineData(true)]
    public void ANodeAtThePrintedDefaultsMapsLikeANodeThatStoresNone(bool metric)
    {
        GodotNode Scene(Func<string, Dictionary<string, object?>> props)
        {
            var camera = Node("Camera", "Camera3D", null, AddonNames.GrinFilmCamera, props(AddonNames.GrinFilmCamera));
            GodotNode[] rest = metric
                ? [Node("Hole", "Node3D", null, AddonNames.MetricSource3D, props(AddonNames.MetricSource3D))]
                : [Node("Lens", "Node3D", null, AddonNames.FieldSource3D, props(AddonNames.FieldSource3D)), Node("Grid", "Node", null, AddonNames.FieldGrid3D, props(AddonNames.FieldGrid3D))];
            return Node("Main", "Node3D", children: [camera, .. rest]);
        }
        SceneDescription live = GodotSnapshotBuilder.DescribeGodotScene(Scene(LiveDefaults), out var liveWarnings);
        SceneDescription stored = GodotSnapshotBuilder.DescribeGodotScene(Scene(_ => new Dictionary<string, object?>()), out var storedWarnings);
        Assert.Equal(storedWarnings, liveWarnings);
        Assert.Equal(stored.Camera, live.Camera);
        Assert.Equal(stored.Render, live.Render);
        Assert.Equal(stored.Fields, live.Fields);
        Assert.Equal(stored.Metric, live.Metric);
        Assert.Equal(metric ? 0 : 1, live.Fields.Count);
        Assert.Equal(metric, live.Metric is not null);
    }

    /// <summary>The exports the live reader asks a node for, at their printed defaults, as plain values (LiveSceneReader.ToPlain).</summary>
    private static Dictionary<string, object?> LiveDefaults(string node)
    {
        AddonScript script = Scripts.Single(s => s.ClassName == node);
        Type type = NodeReferencePage.TypeOf(script)!;
        var read = LivePropertyNames.ForNode(script.BaseName, node, typeof(Node3D).IsAssignableFrom(type)).ToHashSet();
        var props = new Dictionary<string, object?>();
        foreach (ScriptMember m in script.Exports.Where(e => read.Contains(e.Name)))
        {
            object? v = ExportDefault.Of(type, type.GetProperty(m.Name)!, m.Initializer, $"{script.File}:{m.Line}");
            object? plain = v switch
            {
                null => null, // a Nil Variant (an empty Texture2D): the reader skips it
                Enum e => (double)Convert.ToInt64(e),
                int or long => Convert.ToDouble(v),
                Color c => Conversions.ToGodotColor(c),
                Vector3 x => Conversions.ToDouble3(x),
                _ => v,
            };
            if (plain is not null) props[m.Name] = plain;
        }
        return props;
    }

    [Fact]
    public void AnInitializerTheEvaluatorCannotReadFailsWithItsScriptLine()
    {
        PropertyInfo resolution = typeof(XPrimeRay.Addon.FieldGrid3D).GetProperty(nameof(XPrimeRay.Addon.FieldGrid3D.Resolution))!;
        var e = Assert.Throws<InvalidOperationException>(() => ExportDefault.Of(typeof(XPrimeRay.Addon.FieldGrid3D), resolution, "System.Math.Max(2, 3)", "FieldGrid3D.cs:12"));
        Assert.Contains("FieldGrid3D.cs:12", e.Message);
        Assert.Equal(new RenderSettingsDesc().FieldGridResolution, ExportDefault.Of(typeof(XPrimeRay.Addon.FieldGrid3D), resolution, "D.FieldGridResolution", "FieldGrid3D.cs:12"));
        Assert.Equal(0, ExportDefault.Of(typeof(XPrimeRay.Addon.FieldGrid3D), resolution, null, "FieldGrid3D.cs:12"));
    }
}
