using System;
using System.Collections.Generic;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>
/// A formula compiled once to a delegate that yields its value and all partial derivatives together.
/// Immutable and thread-safe; <see cref="Evaluate"/> does not allocate.
/// </summary>
public sealed class CompiledFunction
{
    /// <summary>Reads variables from, and writes partials to, blocks of <see cref="Variables"/>.Count doubles.</summary>
    internal delegate double Kernel(nint variables, nint partials);

    private readonly Kernel _kernel;
    private readonly string[] _variables;

    internal CompiledFunction(string source, string[] variables, Kernel kernel)
    {
        Source = source;
        _variables = variables;
        _kernel = kernel;
    }

    /// <summary>The formula as written.</summary>
    public string Source { get; }

    /// <summary>Variable names; <see cref="Evaluate"/>'s spans follow this order.</summary>
    public IReadOnlyList<string> Variables => _variables;

    /// <summary>
    /// The formula's value at <paramref name="variables"/>; <paramref name="partials"/>[i] receives the exact
    /// ∂f/∂<see cref="Variables"/>[i]. Both spans need at least <see cref="Variables"/>.Count elements.
    /// </summary>
    public unsafe double Evaluate(ReadOnlySpan<double> variables, Span<double> partials)
    {
        if (variables.Length < _variables.Length)
            throw new ArgumentException($"need {_variables.Length} variable values, got {variables.Length}", nameof(variables));
        if (partials.Length < _variables.Length)
            throw new ArgumentException($"need room for {_variables.Length} partials, got {partials.Length}", nameof(partials));
        fixed (double* v = variables)
        fixed (double* p = partials)
            return _kernel((nint)v, (nint)p);
    }

    public override string ToString() => Source;
}
