using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using System.Reflection.Emit;

namespace XPrimeRay.RendererCore.Tests.Architecture;

/// <summary>
/// Which RendererCore folders each folder names, read from the compiled assembly: signatures (base types,
/// interfaces, fields, parameters, returns, generic arguments and constraints) and every type, method and field
/// token in method bodies. Source-level <c>using</c> lines would miss fully qualified names and over-count unused
/// imports; the IL is what the code actually depends on.
/// </summary>
internal static class NamespaceDependencies
{
    private const string Root = "XPrimeRay.RendererCore.";

    private static readonly Dictionary<short, OpCode> OpCodesByValue = typeof(OpCodes)
        .GetFields(BindingFlags.Public | BindingFlags.Static)
        .Select(f => (OpCode)f.GetValue(null)!)
        .ToDictionary(o => o.Value);

    /// <summary>The folder of a RendererCore type below RendererCore ("Accel.Mesh" for XPrimeRay.RendererCore.Accel.Mesh.X), or null.</summary>
    public static string? FolderOf(Type? type)
    {
        while (type is { IsNested: true }) type = type.DeclaringType;
        string? ns = type?.Namespace;
        if (ns is null || !ns.StartsWith(Root, StringComparison.Ordinal)) return null;
        return ns.Substring(Root.Length);
    }

    /// <summary>Every (from-folder, to-folder) edge with one example of the type that causes it.</summary>
    public static Dictionary<(string From, string To), string> Edges(Assembly assembly)
    {
        var edges = new Dictionary<(string, string), string>();
        foreach (Type type in assembly.GetTypes())
        {
            string? from = FolderOf(type);
            if (from is null) continue;
            foreach (Type used in Referenced(type))
            {
                string? to = FolderOf(used);
                if (to is null || to == from) continue;
                edges.TryAdd((from, to), $"{type.FullName} -> {used.FullName}");
            }
        }
        return edges;
    }

    private static IEnumerable<Type> Referenced(Type type)
    {
        const BindingFlags all = BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.Instance |
                                 BindingFlags.Static | BindingFlags.DeclaredOnly;
        var found = new List<Type>();
        var seen = new HashSet<Type>();
        void Add(Type? t)
        {
            // Self-referential constraints (T : IEquatable<T>) would recurse forever without the seen set.
            if (t is null || !seen.Add(t)) return;
            if (t.HasElementType) { Add(t.GetElementType()); return; }
            if (t.IsGenericType && !t.IsGenericTypeDefinition)
            {
                found.Add(t.GetGenericTypeDefinition());
                foreach (Type a in t.GetGenericArguments()) Add(a);
                return;
            }
            if (t.IsGenericParameter)
            {
                foreach (Type c in t.GetGenericParameterConstraints()) Add(c);
                return;
            }
            found.Add(t);
        }

        Add(type.BaseType);
        foreach (Type i in type.GetInterfaces()) Add(i);
        if (type.IsGenericTypeDefinition) foreach (Type g in type.GetGenericArguments()) Add(g);
        foreach (FieldInfo f in type.GetFields(all)) Add(f.FieldType);
        foreach (PropertyInfo p in type.GetProperties(all)) Add(p.PropertyType);
        foreach (MethodBase m in type.GetMethods(all).Cast<MethodBase>().Concat(type.GetConstructors(all)))
        {
            if (m is MethodInfo mi)
            {
                Add(mi.ReturnType);
                if (mi.IsGenericMethodDefinition) foreach (Type g in mi.GetGenericArguments()) Add(g);
            }
            foreach (ParameterInfo p in m.GetParameters()) Add(p.ParameterType);
            foreach (MemberInfo member in BodyTokens(m)) Add(member as Type ?? member.DeclaringType);
        }
        return found;
    }

    private static IEnumerable<MemberInfo> BodyTokens(MethodBase method)
    {
        byte[]? il;
        try { il = method.GetMethodBody()?.GetILAsByteArray(); }
        catch (InvalidOperationException) { yield break; }
        if (il is null) yield break;
        Type[]? typeArgs = method.DeclaringType is { IsGenericType: true } d ? d.GetGenericArguments() : null;
        Type[]? methodArgs = method.IsGenericMethod ? method.GetGenericArguments() : null;
        int i = 0;
        while (i < il.Length)
        {
            short value = il[i] == 0xFE ? (short)(0xFE00 | il[i + 1]) : il[i];
            i += il[i] == 0xFE ? 2 : 1;
            OpCode op = OpCodesByValue[value];
            switch (op.OperandType)
            {
                case OperandType.InlineMethod:
                case OperandType.InlineField:
                case OperandType.InlineType:
                case OperandType.InlineTok:
                    MemberInfo? member = null;
                    try { member = method.Module.ResolveMember(BitConverter.ToInt32(il, i), typeArgs, methodArgs); }
                    catch (ArgumentException) { }
                    if (member is not null)
                    {
                        yield return member;
                        if (member is MethodInfo called)
                        {
                            yield return called.ReturnType;
                            if (called.IsGenericMethod) foreach (Type g in called.GetGenericArguments()) yield return g;
                        }
                        if (member is FieldInfo field) yield return field.FieldType;
                    }
                    i += 4;
                    break;
                case OperandType.InlineSwitch:
                    i += 4 + 4 * BitConverter.ToInt32(il, i);
                    break;
                case OperandType.InlineI8:
                case OperandType.InlineR:
                    i += 8;
                    break;
                case OperandType.InlineNone:
                    break;
                case OperandType.ShortInlineBrTarget:
                case OperandType.ShortInlineI:
                case OperandType.ShortInlineVar:
                    i += 1;
                    break;
                case OperandType.InlineVar:
                    i += 2;
                    break;
                default:
                    i += 4;
                    break;
            }
        }
    }
}
