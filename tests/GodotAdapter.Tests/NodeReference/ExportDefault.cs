using System;
using System.Globalization;
using System.Linq;
using System.Reflection;
using System.Text.RegularExpressions;

namespace XPrimeRay.GodotAdapter.Tests.NodeReference;

/// <summary>
/// The value a new node's export starts with, from its initializer's text. A node cannot be constructed without the
/// native engine, so the initializer is evaluated here instead, in the forms the scripts use: a literal; a member of a
/// <c>private static readonly T D = new();</c> defaults object (read through reflection, so the value is the core's own);
/// an enum member or a static member of the property's type (<c>Transform3D.Identity</c>); a cast or a call of one of
/// the node's private static helpers around one of these; <c>new(…)</c> of number literals; <c>new()</c> of a NodePath.
/// Anything else throws, naming the script line, so a new form is added here rather than documented wrongly.
/// </summary>
internal static class ExportDefault
{
    private static readonly Regex Cast = new(@"^\((?<type>\w+)\)(?<inner>.+)$");
    private static readonly Regex Call = new(@"^(?<method>\w+)\((?<arg>.+)\)$");
    private static readonly Regex Member = new(@"^(?<owner>\w+)\.(?<member>\w+)$");
    private static readonly Regex Construct = new(@"^new\((?<args>[^()]*)\)$");

    /// <summary>The start value of <paramref name="property"/> of <paramref name="node"/>, whose initializer is <paramref name="initializer"/> (null: none).</summary>
    public static object? Of(Type node, PropertyInfo property, string? initializer, string where)
    {
        Type type = property.PropertyType;
        if (initializer is null) return type.IsValueType ? Activator.CreateInstance(type) : null;
        object? value = Evaluate(node, type, initializer.Trim(), where);
        return value is null || value == Empty.Path || type.IsInstanceOfType(value) ? value : ConvertTo(value, type, where);
    }

    private static object? Evaluate(Type node, Type type, string e, string where)
    {
        if (e is "true" or "false") return e == "true";
        if (e == "\"\"") return "";
        if (double.TryParse(e.TrimEnd('f', 'd'), NumberStyles.Float, CultureInfo.InvariantCulture, out double number)) return number;
        if (e == "new()" && type == typeof(Godot.NodePath)) return Empty.Path;
        if (Construct.Match(e) is { Success: true } n) return New(type, n.Groups["args"].Value, where);
        if (Cast.Match(e) is { Success: true } c) return Evaluate(node, type, c.Groups["inner"].Value, where);
        if (Call.Match(e) is { Success: true } call)
        {
            MethodInfo method = node.GetMethod(call.Groups["method"].Value, BindingFlags.NonPublic | BindingFlags.Public | BindingFlags.Static)
                ?? throw Unknown(e, where);
            Type parameter = method.GetParameters().Single().ParameterType;
            return method.Invoke(null, [Evaluate(node, parameter, call.Groups["arg"].Value, where)]);
        }
        if (Member.Match(e) is { Success: true } m)
        {
            string owner = m.Groups["owner"].Value, member = m.Groups["member"].Value;
            if (node.GetField(owner, BindingFlags.NonPublic | BindingFlags.Static) is { } defaults)
                return Read(defaults.GetValue(null) ?? throw Unknown(e, where), member, BindingFlags.Public | BindingFlags.Instance) ?? throw Unknown(e, where);
            if (type.IsEnum && type.Name == owner) return Enum.Parse(type, member);
            if (type.Name == owner) return Read(null, member, BindingFlags.Public | BindingFlags.Static, type) ?? throw Unknown(e, where);
        }
        throw Unknown(e, where);
    }

    private static object? Read(object? target, string member, BindingFlags flags, Type? staticType = null)
    {
        Type t = staticType ?? target!.GetType();
        if (t.GetProperty(member, flags) is { } p) return p.GetValue(target);
        return t.GetField(member, flags)?.GetValue(target);
    }

    /// <summary>A value type built from number literals, e.g. <c>new(1f, 0.6f, 0.1f)</c> for a Color.</summary>
    private static object New(Type type, string args, string where)
    {
        string[] parts = args.Split(',', StringSplitOptions.TrimEntries | StringSplitOptions.RemoveEmptyEntries);
        float[] values = parts.Select(a => float.Parse(a.TrimEnd('f'), NumberStyles.Float, CultureInfo.InvariantCulture)).ToArray();
        foreach (ConstructorInfo ctor in type.GetConstructors())
        {
            ParameterInfo[] ps = ctor.GetParameters();
            if (ps.Length < values.Length || ps.Any(p => p.ParameterType != typeof(float)) || ps.Skip(values.Length).Any(p => !p.HasDefaultValue)) continue;
            return ctor.Invoke(ps.Select((p, i) => i < values.Length ? values[i] : p.DefaultValue).ToArray());
        }
        throw Unknown($"new({args})", where);
    }

    private static object ConvertTo(object value, Type type, string where)
    {
        if (type.IsEnum) return Enum.ToObject(type, value);
        if (value is IConvertible && typeof(IConvertible).IsAssignableFrom(type)) return System.Convert.ChangeType(value, type, CultureInfo.InvariantCulture);
        throw new InvalidOperationException($"{where}: the initializer gives a {value.GetType().Name}, not the property's {type.Name}");
    }

    private static InvalidOperationException Unknown(string e, string where) =>
        new($"{where}: cannot evaluate the initializer '{e}' without the engine; write it as a literal or as a member of a "
            + "'private static readonly T D = new();' defaults object, or teach NodeReference/ExportDefault the new form");

    /// <summary>Stand-ins for reference values that cannot be built without the engine.</summary>
    public static class Empty
    {
        /// <summary>An empty NodePath (Godot's NodePath constructor is native).</summary>
        public static readonly object Path = new();
    }
}
