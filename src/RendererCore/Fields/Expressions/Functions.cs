using System;
using System.Collections.Generic;
using System.Linq;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>Built-in functions. <see cref="Sign"/> and <see cref="Step"/> only appear in derivatives.</summary>
internal enum FunctionKind : byte
{
    Sqrt, Exp, Log, Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Sinh, Cosh, Tanh, Abs, Min, Max,
    /// <summary>−1, 0 or 1 (NaN stays NaN): derivative of abs.</summary>
    Sign,
    /// <summary>Heaviside step with H(0) = ½: selects the active branch in derivatives of min and max.</summary>
    Step,
}

/// <summary>Names, arities and the scalar semantics shared by constant folding, the compiler and tests.</summary>
internal static class Functions
{
    private static readonly Dictionary<string, FunctionKind> ByName = new(StringComparer.Ordinal)
    {
        ["sqrt"] = FunctionKind.Sqrt, ["exp"] = FunctionKind.Exp, ["log"] = FunctionKind.Log,
        ["sin"] = FunctionKind.Sin, ["cos"] = FunctionKind.Cos, ["tan"] = FunctionKind.Tan,
        ["asin"] = FunctionKind.Asin, ["acos"] = FunctionKind.Acos, ["atan"] = FunctionKind.Atan,
        ["atan2"] = FunctionKind.Atan2, ["sinh"] = FunctionKind.Sinh, ["cosh"] = FunctionKind.Cosh,
        ["tanh"] = FunctionKind.Tanh, ["abs"] = FunctionKind.Abs, ["min"] = FunctionKind.Min,
        ["max"] = FunctionKind.Max,
    };

    /// <summary>pow(a, b) is parsed straight to the ^ operator, so it is not a <see cref="FunctionKind"/>.</summary>
    public const string PowName = "pow";

    /// <summary>Every name a user may call, for error messages.</summary>
    public static string UserNames { get; } = string.Join(", ", ByName.Keys.Append(PowName));

    public static bool TryLookup(string name, out FunctionKind kind) => ByName.TryGetValue(name, out kind);

    public static bool IsUserName(string name) => name == PowName || ByName.ContainsKey(name);

    public static int Arity(FunctionKind kind) =>
        kind is FunctionKind.Atan2 or FunctionKind.Min or FunctionKind.Max ? 2 : 1;

    public static string Name(FunctionKind kind) => kind.ToString().ToLowerInvariant();

    public static double Apply(FunctionKind kind, double a, double b) => kind switch
    {
        FunctionKind.Sqrt => Math.Sqrt(a),
        FunctionKind.Exp => Math.Exp(a),
        FunctionKind.Log => Math.Log(a),
        FunctionKind.Sin => Math.Sin(a),
        FunctionKind.Cos => Math.Cos(a),
        FunctionKind.Tan => Math.Tan(a),
        FunctionKind.Asin => Math.Asin(a),
        FunctionKind.Acos => Math.Acos(a),
        FunctionKind.Atan => Math.Atan(a),
        FunctionKind.Atan2 => Math.Atan2(a, b),
        FunctionKind.Sinh => Math.Sinh(a),
        FunctionKind.Cosh => Math.Cosh(a),
        FunctionKind.Tanh => Math.Tanh(a),
        FunctionKind.Abs => Math.Abs(a),
        FunctionKind.Min => Math.Min(a, b),
        FunctionKind.Max => Math.Max(a, b),
        FunctionKind.Sign => Sign(a),
        FunctionKind.Step => Step(a),
        _ => throw new ArgumentOutOfRangeException(nameof(kind)),
    };

    // Math.Sign throws on NaN; a renderer would rather see the NaN.
    public static double Sign(double v) => v > 0 ? 1.0 : v < 0 ? -1.0 : v == 0 ? 0.0 : double.NaN;

    public static double Step(double v) => v > 0 ? 1.0 : v < 0 ? 0.0 : v == 0 ? 0.5 : double.NaN;
}
