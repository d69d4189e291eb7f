namespace XPrimeRay.RendererCore.Fields.Expressions;

internal enum TokenKind : byte
{
    Number,
    Identifier,
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    LeftParen,
    RightParen,
    Comma,
    End,
}

/// <summary>One lexical unit of a formula; <see cref="Column"/> is 1-based so it can go straight into messages.</summary>
internal readonly record struct Token(TokenKind Kind, int Column, string Text, double Number)
{
    /// <summary>How the token reads in an error message.</summary>
    public string Describe() => Kind switch
    {
        TokenKind.End => "end of formula",
        TokenKind.Number => $"number '{Text}'",
        _ => $"'{Text}'",
    };
}
