using System;
using System.Collections.Generic;
using System.Globalization;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>Splits a formula into tokens; numbers follow the invariant culture (dot decimal, optional e-exponent).</summary>
internal static class Tokenizer
{
    public static List<Token> Tokenize(string formula)
    {
        var tokens = new List<Token>();
        int i = 0;
        while (i < formula.Length)
        {
            char c = formula[i];
            if (char.IsWhiteSpace(c)) { i++; continue; }
            int column = i + 1;
            if (char.IsAsciiDigit(c) || c == '.')
            {
                tokens.Add(ReadNumber(formula, ref i));
                continue;
            }
            if (char.IsAsciiLetter(c) || c == '_')
            {
                int start = i;
                while (i < formula.Length && (char.IsAsciiLetterOrDigit(formula[i]) || formula[i] == '_')) i++;
                tokens.Add(new Token(TokenKind.Identifier, column, formula[start..i], 0));
                continue;
            }
            TokenKind kind = c switch
            {
                '+' => TokenKind.Plus,
                '-' => TokenKind.Minus,
                '*' => TokenKind.Star,
                '/' => TokenKind.Slash,
                '^' => TokenKind.Caret,
                '(' => TokenKind.LeftParen,
                ')' => TokenKind.RightParen,
                ',' => TokenKind.Comma,
                _ => throw new ExpressionException(
                    $"unexpected character '{c}' at column {column}; use numbers, variables, functions, + - * / ^, parentheses and commas",
                    column, formula),
            };
            tokens.Add(new Token(kind, column, c.ToString(), 0));
            i++;
        }
        tokens.Add(new Token(TokenKind.End, formula.Length + 1, "", 0));
        return tokens;
    }

    private static Token ReadNumber(string formula, ref int i)
    {
        int start = i;
        int column = i + 1;
        int digits = SkipDigits(formula, ref i);
        if (i < formula.Length && formula[i] == '.')
        {
            i++;
            digits += SkipDigits(formula, ref i);
        }
        if (digits == 0)
            throw new ExpressionException(
                $"malformed number at column {column}; a lone '.' needs digits, e.g. 0.5", column, formula);
        if (i < formula.Length && (formula[i] == 'e' || formula[i] == 'E') && ExponentFollows(formula, i + 1))
        {
            i++;
            if (formula[i] == '+' || formula[i] == '-') i++;
            SkipDigits(formula, ref i);
        }
        string text = formula[start..i];
        double value = double.Parse(text, NumberStyles.Float, CultureInfo.InvariantCulture);
        if (!double.IsFinite(value))
            throw new ExpressionException(
                $"number '{text}' at column {column} is too large for a double (limit about 1.8e308)", column, formula);
        return new Token(TokenKind.Number, column, text, value);
    }

    /// <summary>
    /// An 'e' after a number starts an exponent only if digits follow (optionally signed); otherwise it is left
    /// for the parser, which then reports the missing '*' in e.g. "2e" instead of a confusing number error.
    /// </summary>
    private static bool ExponentFollows(string formula, int i)
    {
        if (i < formula.Length && (formula[i] == '+' || formula[i] == '-')) i++;
        return i < formula.Length && char.IsAsciiDigit(formula[i]);
    }

    private static int SkipDigits(string formula, ref int i)
    {
        int start = i;
        while (i < formula.Length && char.IsAsciiDigit(formula[i])) i++;
        return i - start;
    }
}
