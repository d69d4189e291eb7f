using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// Parses Godot's text resource format (.tscn, .tres; format 3) into sections and values. It reads the
/// whole value grammar — numbers, strings, &amp;"names", ^"paths", constructors, arrays, dictionaries,
/// values spanning lines — so unknown properties are skipped safely; only the constructors the mapper
/// needs are interpreted (see <see cref="GodotValues"/>). The first syntax error stops the parse with a
/// <see cref="SceneFileException"/> naming its line and column.
/// </summary>
internal sealed class TscnParser
{
    /// <summary>Deepest nesting of arrays, dictionaries and constructors, as the JSON reader's limit (64).</summary>
    public const int MaxDepth = 64;

    private readonly string _text;
    private readonly string _file;
    private int _pos, _line = 1, _lineStart, _depth;

    private TscnParser(string text, string file) { _text = text; _file = file; }

    public static List<TscnSection> Parse(string text, string file) => new TscnParser(text, file).Document();

    private int Column => _pos - _lineStart + 1;

    private List<TscnSection> Document()
    {
        var sections = new List<TscnSection>();
        while (true)
        {
            SkipSpace();
            if (_pos >= _text.Length) return sections;
            int line = _line, col = Column;
            if (_text[_pos] == '[')
            {
                _pos++;
                SkipSpace();
                var s = new TscnSection(Identifier("a section tag such as node or sub_resource"), line, col);
                while (true)
                {
                    SkipSpace();
                    if (Peek() == ']') { _pos++; break; }
                    if (_pos >= _text.Length) throw Error(line, col, $"section [{s.Tag} is not closed", "add ']' at the end of the header line");
                    string key = Identifier("an attribute name or ']'");
                    Expect('=', $"after attribute {key}");
                    s.Attributes[key] = Value();
                }
                sections.Add(s);
            }
            else
            {
                if (sections.Count == 0) throw Error(line, col, "a property comes before the first [section]", "start the file with a header such as [gd_scene format=3]");
                string key = Identifier("a property name or a [section]");
                Expect('=', $"after property {key}");
                sections[^1].Properties.Add(new TscnProperty(key, Value(), line, col));
            }
        }
    }

    private object? Value()
    {
        SkipSpace();
        int line = _line, col = Column;
        if (_pos >= _text.Length) throw Error(line, col, "the file ends where a value was expected", "complete the value");
        char c = _text[_pos];
        if (c == '"') return QuotedString();
        if (c == '&' && Peek(1) == '"') { _pos++; return QuotedString(); }
        if (c == '^' && Peek(1) == '"') { _pos++; return new GodotNodePath(QuotedString()); }
        if (c == '-' || c == '+' || c == '.' || char.IsAsciiDigit(c)) return Number();
        if (c == '[') return List('[', ']', line, col);
        if (c == '{') return Dictionary(line, col);
        if (IsIdentifierStart(c)) return IdentifierValue(line, col);
        throw Error(line, col, $"unexpected '{c}' where a value was expected", "write a number, a \"string\", true/false or a constructor such as Vector3(0, 0, 0)");
    }

    private object? IdentifierValue(int line, int col)
    {
        string name = Identifier("a value");
        switch (name)
        {
            case "true": return true;
            case "false": return false;
            case "null": return null;
            case "inf": return double.PositiveInfinity;
            case "inf_neg": return double.NegativeInfinity;
            case "nan": return double.NaN;
        }
        SkipSpace();
        if (Peek() == '[') // typed array: Array[Type]([...])
        {
            _pos++;
            SkipSpace();
            name += "[" + Identifier("an element type") + "]";
            Expect(']', "after the element type");
            SkipSpace();
        }
        if (Peek() != '(') throw Error(line, col, $"unknown bare word '{name}'", "quote strings (\"text\"); the bare words are true, false, null, inf, inf_neg and nan");
        var args = List('(', ')', line, col);
        return Construct(name, args, line, col);
    }

    private object? Construct(string name, List<object?> args, int line, int col)
    {
        switch (name)
        {
            case "Vector3" or "Vector3i":
                double[] v = Numbers(name, args, 3, line, col);
                return new Double3(v[0], v[1], v[2]);
            case "Vector2" or "Vector2i":
                double[] w = Numbers(name, args, 2, line, col);
                return new GodotVector2(w[0], w[1]);
            case "Color":
                if (args.Count == 3) args.Add(1.0);
                double[] c = Numbers(name, args, 4, line, col);
                return new GodotColor(c[0], c[1], c[2], c[3]);
            case "Transform3D":
                double[] t = Numbers(name, args, 12, line, col);
                // Godot writes the basis row by row, then the origin (variant_parser.cpp); Affine3 is row-major too.
                return new Affine3(t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8], new Double3(t[9], t[10], t[11]));
            case "Basis":
                double[] b = Numbers(name, args, 9, line, col);
                return new Affine3(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8], default);
            case "SubResource" or "ExtResource":
                if (args.Count != 1 || args[0] is not (string or double))
                    throw Error(line, col, $"{name} takes one id", $"write {name}(\"id\")");
                return new TscnReference(name == "ExtResource", Convert.ToString(args[0], CultureInfo.InvariantCulture)!, line, col);
            case "NodePath":
                return new GodotNodePath(args.Count == 1 && args[0] is string p ? p : throw Error(line, col, "NodePath takes one string", "write NodePath(\"Path/To/Node\")"));
            case "StringName":
                return args.Count == 1 && args[0] is string sn ? sn : throw Error(line, col, "StringName takes one string", "write &\"name\"");
            default:
                return new GodotCall(name, args);
        }
    }

    private double[] Numbers(string name, List<object?> args, int count, int line, int col)
    {
        if (args.Count != count) throw Error(line, col, $"{name} needs {count} numbers, found {args.Count}", $"write {name}({string.Join(", ", new string('0', count).ToCharArray())})");
        double[] r = new double[count];
        for (int i = 0; i < count; i++)
            r[i] = args[i] is double d ? d : throw Error(line, col, $"argument {i + 1} of {name} is not a number", "write plain numbers");
        return r;
    }

    private List<object?> List(char open, char close, int line, int col)
    {
        Expect(open, "");
        using var nested = Nest(line, col);
        var items = new List<object?>();
        while (true)
        {
            SkipSpace();
            if (Peek() == close) { _pos++; return items; }
            if (_pos >= _text.Length) throw Error(line, col, $"'{open}' is never closed", $"add the missing '{close}'");
            object? item = Value();
            SkipSpace();
            if (Peek() == ':') { _pos++; item = new KeyValuePair<object?, object?>(item, Value()); SkipSpace(); } // Object(Type, "key": value)
            items.Add(item);
            if (Peek() == ',') { _pos++; continue; }
            if (_pos >= _text.Length) throw Error(line, col, $"'{open}' is never closed", $"add the missing '{close}'");
            if (Peek() != close) throw Error(_line, Column, $"expected ',' or '{close}'", $"separate items with commas and close with '{close}'");
        }
    }

    private Dictionary<object, object?> Dictionary(int line, int col)
    {
        Expect('{', "");
        using var nested = Nest(line, col);
        var d = new Dictionary<object, object?>();
        while (true)
        {
            SkipSpace();
            if (Peek() == '}') { _pos++; return d; }
            if (_pos >= _text.Length) throw Error(line, col, "'{' is never closed", "add the missing '}'");
            int kl = _line, kc = Column;
            object key = Value() ?? throw Error(kl, kc, "a dictionary key is null", "use a string key");
            Expect(':', "after a dictionary key");
            d[key] = Value();
            SkipSpace();
            if (Peek() == ',') { _pos++; continue; }
            if (_pos >= _text.Length) throw Error(line, col, "'{' is never closed", "add the missing '}'");
            if (Peek() != '}') throw Error(_line, Column, "expected ',' or '}'", "separate entries with commas");
        }
    }

    private double Number()
    {
        int line = _line, col = Column, start = _pos;
        if (Peek() is '-' or '+') _pos++;
        if (_text.AsSpan(_pos).StartsWith("inf"))
        {
            Identifier("inf");
            return _text[start] == '-' ? double.NegativeInfinity : double.PositiveInfinity;
        }
        while (_pos < _text.Length && (char.IsAsciiDigit(_text[_pos]) || _text[_pos] is '.' or 'e' or 'E' || (_text[_pos] is '-' or '+' && _text[_pos - 1] is 'e' or 'E'))) _pos++;
        string s = _text[start.._pos];
        if (!double.TryParse(s, NumberStyles.Float, CultureInfo.InvariantCulture, out double v))
            throw Error(line, col, $"'{s}' is not a number", "write numbers like 1, -0.5 or 2.5e-3");
        return v;
    }

    private string QuotedString()
    {
        int line = _line, col = Column;
        _pos++; // opening quote
        var sb = new StringBuilder();
        while (true)
        {
            if (_pos >= _text.Length) throw Error(line, col, "a string is never closed", "add the closing '\"'");
            char c = _text[_pos++];
            if (c == '"') return sb.ToString();
            if (c == '\n') { _line++; _lineStart = _pos; }
            if (c != '\\') { sb.Append(c); continue; }
            if (_pos >= _text.Length) throw Error(line, col, "a string is never closed", "add the closing '\"'");
            char e = _text[_pos++];
            switch (e)
            {
                case 'n': sb.Append('\n'); break;
                case 't': sb.Append('\t'); break;
                case 'r': sb.Append('\r'); break;
                case 'u' when _pos + 4 <= _text.Length && int.TryParse(_text.AsSpan(_pos, 4), NumberStyles.HexNumber, CultureInfo.InvariantCulture, out int u):
                    sb.Append((char)u); _pos += 4; break;
                default: sb.Append(e); break;
            }
        }
    }

    private string Identifier(string expected)
    {
        int start = _pos;
        if (_pos < _text.Length && IsIdentifierStart(_text[_pos]))
            while (_pos < _text.Length && (char.IsAsciiLetterOrDigit(_text[_pos]) || _text[_pos] is '_' or '/' or '.')) _pos++;
        if (_pos == start)
            throw Error(_line, Column, _pos < _text.Length ? $"expected {expected}, found '{_text[_pos]}'" : $"expected {expected}, found the end of the file", "see Godot's .tscn format: [section attr=value] headers and key = value lines");
        return _text[start.._pos];
    }

    private void Expect(char c, string context)
    {
        SkipSpace();
        if (Peek() == c) { _pos++; return; }
        string found = _pos < _text.Length ? $"'{_text[_pos]}'" : "the end of the file";
        throw Error(_line, Column, $"expected '{c}' {context}, found {found}".Replace("  ", " "), $"insert '{c}'");
    }

    private void SkipSpace()
    {
        while (_pos < _text.Length)
        {
            char c = _text[_pos];
            if (c == '\n') { _pos++; _line++; _lineStart = _pos; }
            else if (c is ' ' or '\t' or '\r' or '\uFEFF') _pos++;
            else if (c == ';') { while (_pos < _text.Length && _text[_pos] != '\n') _pos++; }
            else return;
        }
    }

    /// <summary>Enters one level of nesting until disposed; deeper than <see cref="MaxDepth"/> is an error, not a stack overflow.</summary>
    private DepthScope Nest(int line, int col)
    {
        if (++_depth > MaxDepth)
            throw Error(line, col, $"values nest deeper than {MaxDepth} levels", "Godot never writes such nesting; check the file is not damaged");
        return new DepthScope(this);
    }

    private readonly struct DepthScope(TscnParser parser) : IDisposable
    {
        public void Dispose() => parser._depth--;
    }

    private char Peek(int ahead = 0) => _pos + ahead < _text.Length ? _text[_pos + ahead] : '\0';

    private static bool IsIdentifierStart(char c) => char.IsAsciiLetter(c) || c == '_';

    private SceneFileException Error(int line, int col, string problem, string fix) =>
        new([new SceneFileError(_file, line, col, "the text scene", problem, fix)]);
}
