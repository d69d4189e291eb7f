using System;
using System.Collections.Generic;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>
/// Recursive-descent parser. Grammar, loosest first:
/// <code>
/// sum     := product (('+' | '-') product)*
/// product := unary (('*' | '/') unary)*
/// unary   := ('-' | '+') unary | power
/// power   := primary ('^' unary)?          right-associative; -x^2 = -(x^2), 2^-x = 2^(-x)
/// primary := number | constant | variable | function '(' sum (',' sum)* ')' | '(' sum ')'
/// </code>
/// </summary>
internal sealed class Parser
{
    /// <summary>Deep enough for any hand-written formula, shallow enough never to overflow the stack.</summary>
    private const int MaxDepth = 200;

    /// <summary>Bounds the length of operator chains, which later passes walk recursively.</summary>
    private const int MaxTokens = 4000;

    private readonly string _formula;
    private readonly IReadOnlyList<string> _variables;
    private readonly List<Token> _tokens;
    private int _position;
    private int _depth;

    private Parser(string formula, IReadOnlyList<string> variables)
    {
        _formula = formula;
        _variables = variables;
        _tokens = Tokenizer.Tokenize(formula);
        if (_tokens.Count - 1 > MaxTokens) // the End marker does not count
            throw Error(_tokens[MaxTokens], $"formula too long at column {_tokens[MaxTokens].Column}; at most {MaxTokens} numbers, names and symbols are allowed");
    }

    /// <summary>Parses <paramref name="formula"/> over <paramref name="variables"/> (index = position in the list).</summary>
    public static ExprNode Parse(string formula, IReadOnlyList<string> variables)
    {
        ArgumentNullException.ThrowIfNull(formula);
        var parser = new Parser(formula, variables);
        if (parser.Current.Kind == TokenKind.End)
            throw new ExpressionException("formula is empty at column 1; write an expression such as 1.5 + 0.1*y", 1, formula);
        ExprNode result = parser.ParseSum();
        Token rest = parser.Current;
        if (rest.Kind != TokenKind.End)
            throw parser.Error(rest, rest.Kind == TokenKind.RightParen
                ? $"unexpected ')' at column {rest.Column}; it has no matching '('"
                : $"unexpected {rest.Describe()} at column {rest.Column}; expected an operator (+ - * / ^) or the end of the formula{MissingStarHint(rest)}");
        return result;
    }

    private Token Current => _tokens[_position];

    private Token Advance() => _tokens[_position++];

    private ExprNode ParseSum()
    {
        ExprNode left = ParseProduct();
        while (Current.Kind is TokenKind.Plus or TokenKind.Minus)
        {
            var op = Advance().Kind == TokenKind.Plus ? BinaryOperator.Add : BinaryOperator.Subtract;
            left = new BinaryNode(op, left, ParseProduct());
        }
        return left;
    }

    private ExprNode ParseProduct()
    {
        ExprNode left = ParseUnary();
        while (Current.Kind is TokenKind.Star or TokenKind.Slash)
        {
            var op = Advance().Kind == TokenKind.Star ? BinaryOperator.Multiply : BinaryOperator.Divide;
            left = new BinaryNode(op, left, ParseUnary());
        }
        return left;
    }

    private ExprNode ParseUnary()
    {
        Token token = Current;
        if (++_depth > MaxDepth)
            throw Error(token, $"formula nests too deeply at column {token.Column}; at most {MaxDepth} levels of parentheses, signs and powers are allowed");
        try
        {
            if (token.Kind == TokenKind.Minus) { Advance(); return new NegateNode(ParseUnary()); }
            if (token.Kind == TokenKind.Plus) { Advance(); return ParseUnary(); }
            return ParsePower();
        }
        finally { _depth--; }
    }

    private ExprNode ParsePower()
    {
        ExprNode basis = ParsePrimary();
        if (Current.Kind != TokenKind.Caret) return basis;
        Advance();
        return new BinaryNode(BinaryOperator.Power, basis, ParseUnary());
    }

    private ExprNode ParsePrimary()
    {
        Token token = Advance();
        switch (token.Kind)
        {
            case TokenKind.Number:
                return new NumberNode(token.Number);
            case TokenKind.LeftParen:
                ExprNode inner = ParseSum();
                ExpectClose(token);
                return inner;
            case TokenKind.Identifier:
                return ParseIdentifier(token);
            case TokenKind.End:
                throw Error(token, $"unexpected end of formula at column {token.Column}; expected a number, variable, function or '(' to finish it");
            default:
                throw Error(token, $"unexpected {token.Describe()} at column {token.Column}; expected a number, variable, function or '('");
        }
    }

    private ExprNode ParseIdentifier(Token name)
    {
        bool isCall = Current.Kind == TokenKind.LeftParen;
        if (!isCall)
        {
            int index = IndexOfVariable(name.Text);
            if (index >= 0) return new VariableNode(index, name.Text);
            if (name.Text == "pi") return new NumberNode(Math.PI);
            if (name.Text == "e") return new NumberNode(Math.E);
            if (Functions.IsUserName(name.Text))
                throw Error(name, $"function '{name.Text}' at column {name.Column} needs its arguments in parentheses, e.g. {name.Text}(x)");
            throw Error(name, $"unknown variable '{name.Text}' at column {name.Column}; available: {string.Join(", ", _variables)} (and the constants pi, e){CaseHint(name.Text)}");
        }

        bool isPow = name.Text == Functions.PowName;
        FunctionKind kind = default;
        if (!isPow && !Functions.TryLookup(name.Text, out kind))
        {
            string what = IndexOfVariable(name.Text) >= 0 || name.Text is "pi" or "e"
                ? $"'{name.Text}' at column {name.Column} is not a function; write '*' to multiply, e.g. {name.Text}*(...)"
                : $"unknown function '{name.Text}' at column {name.Column}; available: {Functions.UserNames}{CaseHint(name.Text)}";
            throw Error(name, what);
        }

        Token open = Advance();
        var args = new List<ExprNode> { ParseSum() };
        while (Current.Kind == TokenKind.Comma)
        {
            Advance();
            args.Add(ParseSum());
        }
        ExpectClose(open);

        int expected = isPow ? 2 : Functions.Arity(kind);
        if (args.Count != expected)
            throw Error(name, $"wrong number of arguments to {name.Text} at column {name.Column} (expected {expected}, got {args.Count})");
        if (isPow) return new BinaryNode(BinaryOperator.Power, args[0], args[1]);
        return expected == 1 ? new CallNode(kind, args[0]) : new CallNode(kind, args[0], args[1]);
    }

    private void ExpectClose(Token open)
    {
        Token token = Current;
        if (token.Kind == TokenKind.RightParen) { Advance(); return; }
        string found = token.Kind == TokenKind.End ? "the formula ended" : $"found {token.Describe()}";
        throw Error(token, $"expected ')' at column {token.Column} to close the '(' at column {open.Column}, but {found}{MissingStarHint(token)}");
    }

    private int IndexOfVariable(string name)
    {
        for (int i = 0; i < _variables.Count; i++)
            if (_variables[i] == name) return i;
        return -1;
    }

    /// <summary>Something that could start an operand where an operator was expected is most likely "2x" for "2*x".</summary>
    private static string MissingStarHint(Token token) =>
        token.Kind is TokenKind.Identifier or TokenKind.Number or TokenKind.LeftParen
            ? "; write '*' for multiplication, e.g. 2*x"
            : "";

    private string CaseHint(string name)
    {
        string lower = name.ToLowerInvariant();
        if (lower == name) return "";
        bool known = IndexOfVariable(lower) >= 0 || Functions.IsUserName(lower) || lower is "pi" or "e";
        return known ? $"; names are case-sensitive, did you mean '{lower}'?" : "";
    }

    private ExpressionException Error(Token at, string message) => new(message, at.Column, _formula);
}
