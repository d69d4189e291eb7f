using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields.Expressions;

namespace XPrimeRay.RendererCore.Scene.MetricParameters;

/// <summary>
/// One parameter of the scene's "metric", declared once with its metric (see <see cref="MetricParameterTable"/>):
/// its scene key, value type and range, meaning, and how to read and set it on a <see cref="MetricDesc"/>. The
/// scene reader, the trace options, the trace report, Research Mode overrides, the JSON schema and the format
/// docs are all derived from these declarations. The default is read from <c>new MetricDesc()</c>, never re-typed.
/// </summary>
public sealed record MetricParameter
{
    private readonly Func<MetricDesc, MetricValue> _get;
    private readonly Func<MetricDesc, MetricValue, MetricDesc> _with;
    private readonly string? _flatName, _valueName;

    private MetricParameter(string leaf, MetricValueType type, string meaning, Func<MetricDesc, MetricValue> get, Func<MetricDesc, MetricValue, MetricDesc> with)
    {
        Leaf = leaf; Type = type; Meaning = meaning; _get = get; _with = with;
    }

    /// <summary>The key inside its object, e.g. "orbitRadius".</summary>
    public string Leaf { get; }
    /// <summary>The nested object holding the key (null: the "metric" object itself).</summary>
    public MetricParameterGroup? Group { get; init; }
    /// <summary>The key as Research Mode and messages spell it: the leaf, prefixed "group." in a nested object.</summary>
    public string Key => Group is null ? Leaf : $"{Group.Key}.{Leaf}";
    public MetricValueType Type { get; }
    /// <summary>Meaning and unit, one plain-text sentence (docs, schema descriptions, option help).</summary>
    public string Meaning { get; }
    /// <summary>Numbers and whole numbers: the allowed range.</summary>
    public NumberRange Range { get; private init; } = NumberRange.Any;
    /// <summary>Choices: the allowed names in their canonical spelling (matched ignoring case).</summary>
    public IReadOnlyList<string> Choices { get; private init; } = [];
    /// <summary>Choices: what one names, for messages ("observer kind").</summary>
    public string Noun { get; private init; } = "";
    /// <summary>
    /// Choices: the enum whose member names the choices are (null for other types), so a host that stores the choice
    /// as the enum's integer (Godot's .tscn and inspector) can name it.
    /// </summary>
    public Type? ChoiceType { get; private init; }
    /// <summary>Formulas: how many, and the variables they may use.</summary>
    public int FormulaCount { get; private init; }
    public IReadOnlyList<string> FormulaVariables { get; private init; } = [];
    /// <summary>The parameter applies only while this holds (null: whenever its metric type has it).</summary>
    public MetricCondition? Condition { get; init; }

    /// <summary>The name without dots that the trace option (kebab-case) and the JSON report (snake_case) use.</summary>
    public string FlatName { get => _flatName ?? (Group is null ? Leaf : ParameterNameStyle.Join(Group.Key, Leaf)); init => _flatName = value; }
    /// <summary>False for settings that only colour a rendered image, which a single traced ray does not show.</summary>
    public bool PerRay { get; init; } = true;
    /// <summary>The trace option when it is not the kebab-case <see cref="FlatName"/> (several parameters may share one).</summary>
    public string? TraceOptionName { get; init; }
    /// <summary>The option's value placeholder in help and messages; distinguishes parameters sharing one option.</summary>
    public string OptionValueName
    {
        get => _valueName ?? Type switch
        {
            MetricValueType.Number => "NUMBER",
            MetricValueType.WholeNumber => "N",
            MetricValueType.Boolean => "true|false",
            MetricValueType.Choice => string.Join("|", Choices),
            MetricValueType.Color => "R,G,B",
            _ => $"F1;…;F{FormulaCount}",
        };
        init => _valueName = value;
    }

    /// <summary>The <c>xprimeray trace</c> option, e.g. "--throat-radius" (null: none, see <see cref="PerRay"/>).</summary>
    public string? TraceOption => PerRay ? TraceOptionName ?? "--" + ParameterNameStyle.Kebab(FlatName) : null;
    /// <summary>The name in the trace report's "metric_settings", e.g. "throat_radius".</summary>
    public string JsonName => ParameterNameStyle.Snake(FlatName);
    /// <summary>The value of <c>new MetricDesc()</c> (for a group, of its default object).</summary>
    public MetricValue Default => _get(new MetricDesc());

    public MetricValue Get(MetricDesc m) => _get(m);

    /// <summary>The metric with this parameter set (creating its group's object where it was absent); no range check.</summary>
    /// <exception cref="InvalidOperationException">The value is of another type.</exception>
    public MetricDesc With(MetricDesc m, MetricValue value) => _with(m, value);

    /// <summary>Reads a command-line or Research Mode value; the error names the text, not the parameter.</summary>
    public bool TryParse(string text, out MetricValue value, out string error) => MetricValueText.TryParse(this, text, out value, out error);

    /// <summary>The canonical invariant-culture text of a value (numbers round-trip, "R").</summary>
    public string Format(MetricValue value) => MetricValueText.Format(this, value);

    /// <summary>Null when the value is in range; else what it must be (e.g. "must be greater than 0") and how to fix it.</summary>
    public (string Requirement, string Fix)? Check(MetricValue value)
    {
        switch (Type)
        {
            case MetricValueType.Number or MetricValueType.WholeNumber:
                return Range.Contains(value.Number) ? null : (Range.Requirement, Range.Fix);
            case MetricValueType.Choice:
                return CanonicalChoice(value.Name) is not null ? null : ($"must be one of {string.Join(", ", Choices)}", $"use one of {string.Join(", ", Choices)}");
            case MetricValueType.Color:
                Double3 c = value.Color;
                return c.IsFinite() && c.X >= 0 && c.Y >= 0 && c.Z >= 0 ? null
                    : ("must have three finite components ≥ 0", "write linear RGB such as 1,0.9,0.6 (values above 1 are allowed)");
            case MetricValueType.Formulas:
                IReadOnlyList<string> f = value.Formulas;
                if (f.Count != FormulaCount) return ($"must be {FormulaCount} formulas, not {f.Count}", "give them in this order: " + Meaning);
                foreach (string formula in f)
                    if (FormulaError(formula) is { } e) return ($"has a formula '{formula}' that does not parse: {e}", FormulaFix);
                return null;
            default:
                return null;
        }
    }

    /// <summary>Formulas: null when one formula compiles; else the compiler's message.</summary>
    public string? FormulaError(string formula)
    {
        try { ExpressionCompiler.Compile(formula, FormulaVariables); return null; }
        catch (ExpressionException e) { return e.Message; }
    }

    /// <summary>Formulas: how to write one.</summary>
    public string FormulaFix => $"use variables {string.Join(", ", FormulaVariables)} and + − * / ^ and functions";

    /// <summary>Choices: the canonical spelling of <paramref name="name"/> (null when it is not one of them).</summary>
    public string? CanonicalChoice(string name) => Choices.FirstOrDefault(c => string.Equals(c, name, StringComparison.OrdinalIgnoreCase));

    public override string ToString() => Key;

    /// <summary>Parameters are compared by identity: each is declared once.</summary>
    public bool Equals(MetricParameter? other) => ReferenceEquals(this, other);

    public override int GetHashCode() => System.Runtime.CompilerServices.RuntimeHelpers.GetHashCode(this);

    public static MetricParameter Number(string leaf, NumberRange range, string meaning, Func<MetricDesc, double> get, Func<MetricDesc, double, MetricDesc> with) =>
        new(leaf, MetricValueType.Number, meaning, m => MetricValue.OfNumber(get(m)), (m, v) => with(m, v.Number)) { Range = range };

    public static MetricParameter WholeNumber(string leaf, int minimum, string meaning, Func<MetricDesc, int> get, Func<MetricDesc, int, MetricDesc> with) =>
        new(leaf, MetricValueType.WholeNumber, meaning, m => MetricValue.OfWholeNumber(get(m)), (m, v) => with(m, v.WholeNumber)) { Range = NumberRange.AtLeast(minimum) };

    public static MetricParameter Boolean(string leaf, string meaning, Func<MetricDesc, bool> get, Func<MetricDesc, bool, MetricDesc> with) =>
        new(leaf, MetricValueType.Boolean, meaning, m => MetricValue.OfBoolean(get(m)), (m, v) => with(m, v.Boolean));

    /// <summary>One of <c>allowed</c>; <c>lowerCase</c> spells the names in lower case (the format's spelling of observer kinds).</summary>
    public static MetricParameter Choice<T>(string leaf, string noun, IReadOnlyList<T> allowed, string meaning, Func<MetricDesc, T> get,
        Func<MetricDesc, T, MetricDesc> with, bool lowerCase = false) where T : struct, Enum
    {
        string Name(T value) => lowerCase ? value.ToString().ToLowerInvariant() : value.ToString();
        // Plain loops rather than LINQ over the enum: every value-type instantiation of LINQ is JIT-compiled at start-up
        // (the CLI runs without tiered compilation), which cost tens of milliseconds per render.
        string[] names = new string[allowed.Count];
        for (int i = 0; i < names.Length; i++) names[i] = Name(allowed[i]);
        T Parse(string name)
        {
            for (int i = 0; i < names.Length; i++)
                if (string.Equals(names[i], name, StringComparison.OrdinalIgnoreCase)) return allowed[i];
            throw new InvalidOperationException($"'{name}' is not a {noun} ({string.Join(", ", names)})");
        }
        return new MetricParameter(leaf, MetricValueType.Choice, meaning, m => MetricValue.OfChoice(Name(get(m))), (m, v) => with(m, Parse(v.Name)))
        {
            Choices = names, Noun = noun, ChoiceType = typeof(T),
        };
    }

    public static MetricParameter Color(string leaf, string meaning, Func<MetricDesc, Double3> get, Func<MetricDesc, Double3, MetricDesc> with) =>
        new(leaf, MetricValueType.Color, meaning, m => MetricValue.OfColor(get(m)), (m, v) => with(m, v.Color));

    public static MetricParameter Formulas(string leaf, int count, IReadOnlyList<string> variables, string meaning,
        Func<MetricDesc, IReadOnlyList<string>?> get, Func<MetricDesc, IReadOnlyList<string>, MetricDesc> with) =>
        new(leaf, MetricValueType.Formulas, meaning, m => MetricValue.OfFormulas(get(m)), (m, v) => with(m, v.Formulas))
        {
            FormulaCount = count, FormulaVariables = variables,
        };
}
