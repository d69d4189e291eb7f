using System;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// The lines of a text, as spans into it, broken where <see cref="System.IO.StringReader.ReadLine"/> breaks them
/// (\n, \r\n, \r; a final break ends the last line rather than starting an empty one). No allocation per line.
/// </summary>
internal ref struct LineCursor
{
    private ReadOnlySpan<char> _rest;
    private bool _done;

    public LineCursor(ReadOnlySpan<char> text) { _rest = text; _done = text.IsEmpty; }

    /// <summary>The next line without its break; false after the last.</summary>
    public bool Next(out ReadOnlySpan<char> line)
    {
        if (_done) { line = default; return false; }
        int brk = _rest.IndexOfAny('\n', '\r');
        if (brk < 0)
        {
            line = _rest;
            _done = true;
            return true;
        }
        line = _rest[..brk];
        int skip = _rest[brk] == '\r' && brk + 1 < _rest.Length && _rest[brk + 1] == '\n' ? 2 : 1;
        _rest = _rest[(brk + skip)..];
        _done = _rest.IsEmpty;
        return true;
    }
}
