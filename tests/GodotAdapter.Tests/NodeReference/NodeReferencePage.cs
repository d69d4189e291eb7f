using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Reflection;
using System.Text;
using System.Text.RegularExpressions;
using Godot;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using XPrimeRay.SceneHost.Godot;

namespace XPrimeRay.GodotAdapter.Tests.NodeReference;

/// <summary>
/// Writes docs/GODOT_NODES.md, the reference of every addon node and property, from the scripts themselves: exports,
/// types and inspector hints by reflection, defaults by <see cref="ExportDefault"/>, meanings and units from the doc
/// comments (<see cref="AddonScript"/>), and a MetricSource3D parameter's meaning from the metric parameter table,
/// where it is declared once for the scene file, the schema and the trace options.
/// </summary>
internal static class NodeReferencePage
{
    public const string File = "docs/GODOT_NODES.md";
    public const string RefreshCommand = "XPRIMERAY_UPDATE_GENERATED=1 dotnet test tests/GodotAdapter.Tests --filter FullyQualifiedName~NodeReference";

    /// <summary>The page's order: what makes the scene, then what observes a render, then the editor plugin.</summary>
    public static readonly string[] Order =
    [
        AddonNames.GrinFilmCamera, AddonNames.FieldSource3D, AddonNames.FieldGrid3D, AddonNames.MetricSource3D, GodotWormholeMapping.Kind,
        AddonNames.FieldProbe3D, AddonNames.FilmOverlay2D, AddonNames.RayBundle3D, AddonNames.PerfReadout, "XPrimeRayPlugin",
    ];

    /// <summary>The addon's script classes; the plugin is compiled only with TOOLS (the editor), so it may be absent.</summary>
    public static Assembly Addon => typeof(XPrimeRay.Addon.GrinFilmCamera).Assembly;

    public static Type? TypeOf(AddonScript script) => Addon.GetType("XPrimeRay.Addon." + script.ClassName);

    public static string Write(IReadOnlyList<AddonScript> scripts)
    {
        var s = new StringBuilder();
        s.Append("# Godot addon: every node and property\n\n");
        s.Append($"<!-- GENERATED from the addon's scripts ({AddonScript.Folder}): edit their doc comments, not this page; refresh with {RefreshCommand} -->\n\n");
        s.Append("The nodes of the `xprimeray` addon and what each of their properties does; [GODOT_ADDON.md](GODOT_ADDON.md) says how\n");
        s.Append("to install it and the README's \"Use it in Godot\" how to set up a scene. The page is generated from the scripts in\n");
        s.Append($"`{AddonScript.Folder}` by a test that fails when the two differ.\n\n");
        s.Append("- **Type** is the inspector's: `float` is a C# `double`, `int` a C# `int` or `long`; an enum lists its values.\n");
        s.Append("- **Default** is a new node's value. A `.tscn` leaves out a property at its default, and the render reads the\n");
        s.Append("  missing property as that same value, so a saved scene and the running one agree.\n");
        s.Append("- **Unit**: a *scene length* is the scene's unit of length (Godot's metre). Under a metric G = c = 1, so a mass\n");
        s.Append("  or a spin is a length too; *node-local* lengths are scaled by the node's transform.\n");
        s.Append("- **Inspector** is the editor's hint: a slider's range and step (\"or more\": a larger value can be typed in).\n");
        s.Append("- **Script API** lists what a script of your own can read or call on the node.\n\n");
        s.Append("Nodes: ").Append(string.Join(", ", Order.Select(n => $"[{n}](#{n.ToLowerInvariant()})"))).Append(".\n");
        foreach (string name in Order) Node(s, scripts.Single(x => x.ClassName == name));
        return s.ToString();
    }

    private static void Node(StringBuilder s, AddonScript script)
    {
        Type? type = TypeOf(script);
        s.Append($"\n## {script.ClassName}\n\n");
        s.Append($"*Extends {script.BaseName} · `res://addons/xprimeray/{System.IO.Path.GetFileName(script.File)}`*\n\n");
        s.Append(Markdown(script.Summary)).Append('\n');
        s.Append('\n').Append(ReadByTheRender(script, type)).Append('\n');
        if (type is not null && !script.Exports.Any())
        {
            s.Append("\nNo properties.\n");
        }
        else if (type is not null)
        {
            string? group = null;
            bool open = false;
            foreach (ScriptMember m in script.Exports)
            {
                PropertyInfo p = type.GetProperty(m.Name, BindingFlags.Public | BindingFlags.Instance | BindingFlags.DeclaredOnly)!;
                if (p.GetCustomAttribute<ExportGroupAttribute>() is { } g) { group = g.Name; open = false; }
                if (!open)
                {
                    s.Append(group is null ? "\n" : $"\n**{group}**\n\n");
                    s.Append("| Property | Type | Default | Unit | Inspector | What it does |\n|---|---|---|---|---|---|\n");
                    open = true;
                }
                s.Append(Row(script, type, p, m)).Append('\n');
            }
        }
        ScriptMember[] api = script.Members.Where(m => !m.Export).ToArray();
        if (type is null || api.Length == 0) return;
        s.Append("\nScript API:\n\n| Member | What it is |\n|---|---|\n");
        foreach (ScriptMember m in api) s.Append($"| {Signature(type, m.Name)} | {Cell(Markdown(m.Summary))} |\n");
    }

    private static string ReadByTheRender(AddonScript script, Type? type)
    {
        if (type is null) return "An editor plugin with no properties: enable it under Project → Project Settings → Plugins.";
        if (AddonNames.DiagnosticNodes.Contains(script.ClassName))
            return "It only observes the render: the scene mapping skips it, so it changes no film.";
        bool spatial = typeof(Node3D).IsAssignableFrom(type);
        string[] exports = script.Exports.Select(e => e.Name).ToArray();
        string[] inherited = LivePropertyNames.ForNode(script.BaseName, script.ClassName, spatial).Except(exports).ToArray();
        string also = inherited.Length == 0 ? "" : ", the inherited " + string.Join(", ", inherited.Select(n => $"`{n}`"));
        return $"The render reads its exports{also}{(spatial ? " and its global transform" : "")}.";
    }

    private static string Row(AddonScript script, Type type, PropertyInfo p, ScriptMember m)
    {
        object? start = ExportDefault.Of(type, p, m.Initializer, $"{script.File}:{m.Line}");
        string does = Markdown(m.Summary);
        if (script.ClassName == AddonNames.MetricSource3D && AddonNames.Metric.ParameterOf(m.Name) is { } parameter)
            does = Join(parameter.Meaning, does, $"Applies to {AppliesTo(parameter)}; scene file `metric.{parameter.Key}`.");
        if (p.PropertyType.IsEnum)
        {
            // A metric parameter may allow fewer members than its enum has (the geodesic integrators).
            IEnumerable<string> values = Enum.GetNames(p.PropertyType);
            if (script.ClassName == AddonNames.MetricSource3D && AddonNames.Metric.ParameterOf(m.Name) is { Choices.Count: > 0 } choice)
                values = values.Where(v => choice.Choices.Contains(v, StringComparer.OrdinalIgnoreCase));
            does = Join(does, "Values: " + string.Join(", ", values.Select(n => $"`{n}`")) + ".");
        }
        return $"| `{m.Name}` | {TypeName(p.PropertyType)} | {Value(start)} | {Cell(m.Unit ?? "—")} | {Cell(Hint(p))} | {Cell(does)} |";
    }

    private static string AppliesTo(MetricParameter p)
    {
        if (p.Condition is { } c) return $"`{AddonNames.Metric.Parameter(c.Choice)}` = " + string.Join(" or ", c.Values.Select(v => $"`{v}`"));
        IReadOnlyList<MetricKind> kinds = MetricParameterTable.KindsOf(p);
        return kinds.Count == MetricParameterTable.Declarations.Count ? "every `Type`" : "`Type` " + string.Join(", ", kinds.Select(k => $"`{k}`"));
    }

    private static string Join(params string[] parts) => string.Join(" ", parts.Where(t => t.Length > 0));

    private static string TypeName(Type t) => t switch
    {
        _ when t == typeof(double) || t == typeof(float) => "`float`",
        _ when t == typeof(int) || t == typeof(long) => "`int`",
        _ when t == typeof(bool) => "`bool`",
        _ when t == typeof(string) => "`String`",
        _ when t.IsEnum => $"`{t.Name}` (enum)",
        _ => $"`{t.Name}`",
    };

    public static string Value(object? v) => v switch
    {
        null => "none",
        _ when v == ExportDefault.Empty.Path => "empty",
        bool b => b ? "`true`" : "`false`",
        double d => $"`{Number(d)}`",
        float f => $"`{Number(f)}`",
        int or long => $"`{System.Convert.ToString(v, CultureInfo.InvariantCulture)}`",
        Enum e => $"`{e}`",
        string text => $"`\"{text}\"`",
        Color c => $"`Color({Number(c.R)}, {Number(c.G)}, {Number(c.B)}, {Number(c.A)})`",
        Vector3 x => $"`({Number(x.X)}, {Number(x.Y)}, {Number(x.Z)})`",
        Transform3D t when t == Transform3D.Identity => "identity",
        _ => throw new InvalidOperationException($"no page text for a default of type {v.GetType().Name}"),
    };

    /// <summary>Shortest round-trip digits with a plain exponent (1e-8), as the scene format's tables write numbers.</summary>
    private static string Number(double value)
    {
        string r = value.ToString("R", CultureInfo.InvariantCulture);
        int e = r.IndexOf('E');
        return e < 0 ? r : $"{r[..e]}e{int.Parse(r[(e + 1)..], NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture)}";
    }

    private static string Number(float value) => Number(double.Parse(value.ToString("R", CultureInfo.InvariantCulture), CultureInfo.InvariantCulture));

    private static string Hint(PropertyInfo p)
    {
        ExportAttribute export = p.GetCustomAttribute<ExportAttribute>()!;
        switch (export.Hint)
        {
            case PropertyHint.None: return "";
            case PropertyHint.MultilineText: return "multiline text";
            case PropertyHint.ColorNoAlpha: return "no alpha";
            case PropertyHint.Range:
                string[] parts = export.HintString.Split(',');
                var text = new StringBuilder($"{parts[0]} … {parts[1]}");
                if (parts.Contains("or_less")) text.Append(", or less");
                if (parts.Contains("or_greater")) text.Append(", or more");
                if (parts.Length > 2 && double.TryParse(parts[2], NumberStyles.Float, CultureInfo.InvariantCulture, out _)) text.Append($"; step {parts[2]}");
                if (parts.Contains("exp")) text.Append("; exponential slider");
                if (parts.Contains("radians_as_degrees")) text.Append("; edited in degrees");
                return text.ToString();
            default: throw new InvalidOperationException($"{p.DeclaringType!.Name}.{p.Name}: no page text for the hint {export.Hint}");
        }
    }

    private static string Signature(Type type, string name)
    {
        MemberInfo member = type.GetMember(name, BindingFlags.Public | BindingFlags.Instance | BindingFlags.Static | BindingFlags.DeclaredOnly).Single();
        return member switch
        {
            PropertyInfo p => $"`{name}` ({Short(p.PropertyType)}{(p.CanWrite && p.SetMethod!.IsPublic ? "" : ", read-only")})",
            MethodInfo m => $"`{name}({string.Join(", ", m.GetParameters().Select(a => $"{Short(a.ParameterType)} {a.Name}"))})` → {Short(m.ReturnType)}",
            FieldInfo { IsLiteral: true } f => $"`{name}` = `\"{f.GetRawConstantValue()}\"`",
            _ => throw new InvalidOperationException($"{type.Name}.{name}: no page text for a {member.MemberType}"),
        };
    }

    private static string Short(Type t)
    {
        if (t == typeof(double)) return "float";
        if (t == typeof(void)) return "nothing";
        if (Nullable.GetUnderlyingType(t) is { } inner) return Short(inner);
        if (!t.IsGenericType) return t.Name;
        return $"{t.Name[..t.Name.IndexOf('`')]}<{string.Join(", ", t.GetGenericArguments().Select(Short))}>";
    }

    /// <summary>XML doc markup as Markdown: cref and paramref names as code, &lt;c&gt; as code.</summary>
    private static string Markdown(string doc)
    {
        // The charter citations point developers at the design document; the page is for users.
        string t = Regex.Replace(doc, @" \(charter §[^)]*\)", "");
        t = Regex.Replace(t, "<see cref=\"(?:[A-Z]:)?(?<n>[^\"]+)\"\\s*/>", m => $"`{m.Groups["n"].Value.Split('.').Last()}`");
        t = Regex.Replace(t, "<paramref name=\"(?<n>[^\"]+)\"\\s*/>", m => $"`{m.Groups["n"].Value}`");
        t = Regex.Replace(t, "<c>(?<n>.*?)</c>", m => $"`{m.Groups["n"].Value}`");
        return t.Replace("&lt;", "<").Replace("&gt;", ">").Replace("&amp;", "&");
    }

    private static string Cell(string text) => text.Replace("|", "\\|");
}
