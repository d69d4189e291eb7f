using System;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>
/// A formula could not be parsed. <see cref="Exception.Message"/> names the problem, where it is and how to fix it,
/// so scene validation can show it to the user unchanged.
/// </summary>
public sealed class ExpressionException : Exception
{
    /// <summary>1-based character position in <see cref="Formula"/> where the problem was found.</summary>
    public int Column { get; }

    /// <summary>The formula as the user wrote it.</summary>
    public string Formula { get; }

    public ExpressionException(string message, int column, string formula) : base(message)
    {
        Column = column;
        Formula = formula;
    }
}
