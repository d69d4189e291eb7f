using System;
using System.Text.Unicode;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// The lines of UTF-8 text as UTF-16 spans, decoded a block at a time into one reused buffer: the same lines as
/// <see cref="LineCursor"/> over the decoded text (breaks \n, \r\n, \r; leading byte-order marks dropped), without
/// the whole-file string — for a 15 MB OBJ that string is 30 MB of fresh memory whose first-touch page faults
/// cost more than decoding it.
/// </summary>
/// <remarks>The bytes must already be valid UTF-8 (<see cref="LineFormat.ReadCheckedBytes"/>). A line stays valid
/// until the next call of <see cref="Next"/>.</remarks>
internal sealed class Utf8LineCursor
{
    private const int BlockChars = 1 << 16;

    private readonly byte[] _bytes;
    private int _read;            // bytes decoded so far
    private char[] _buffer = new char[BlockChars];
    private int _start, _end;     // undelivered decoded text: _buffer[_start.._end)
    private bool _atStart = true; // no line delivered yet: byte-order marks are still to be dropped

    public Utf8LineCursor(byte[] utf8) { _bytes = utf8; }

    private bool AllDecoded => _read == _bytes.Length;

    /// <summary>The next line without its break; false after the last.</summary>
    public bool Next(out ReadOnlySpan<char> line)
    {
        while (true)
        {
            ReadOnlySpan<char> pending = _buffer.AsSpan(_start, _end - _start);
            int brk = pending.IndexOfAny('\n', '\r');
            // A '\r' ending the block may be the first half of "\r\n": decide once the next block is in.
            bool decided = brk >= 0 && (brk + 1 < pending.Length || pending[brk] == '\n' || AllDecoded);
            if (_atStart && (pending.Length > 0 || AllDecoded))
            {
                int boms = 0;
                while (boms < pending.Length && pending[boms] == '\uFEFF') boms++;
                if (boms < pending.Length || AllDecoded) { _start += boms; _atStart = false; continue; }
            }
            if (decided)
            {
                line = pending[..brk];
                int skip = pending[brk] == '\r' && brk + 1 < pending.Length && pending[brk + 1] == '\n' ? 2 : 1;
                _start += brk + skip;
                return true;
            }
            if (AllDecoded)
            {
                // The text after the last break is a line unless empty (a final break ends the last line).
                line = pending;
                _start = _end;
                return !pending.IsEmpty;
            }
            Refill();
        }
    }

    /// <summary>Moves the undelivered text to the front (growing the buffer for a long line) and decodes the next block.</summary>
    private void Refill()
    {
        int pending = _end - _start;
        if (pending > _buffer.Length / 2) Array.Resize(ref _buffer, 2 * _buffer.Length);
        Array.Copy(_buffer, _start, _buffer, 0, pending);
        _start = 0;
        _end = pending;
        ReadOnlySpan<byte> source = _bytes.AsSpan(_read, Math.Min(_bytes.Length - _read, _buffer.Length - _end));
        bool final = _read + source.Length == _bytes.Length;
        Utf8.ToUtf16(source, _buffer.AsSpan(_end), out int read, out int written, replaceInvalidSequences: false, isFinalBlock: final);
        // A block may end inside a multi-byte sequence: those bytes are decoded with the next block.
        if (read == 0 && written == 0) throw new InvalidOperationException("the UTF-8 text was not validated"); // cannot happen after ReadCheckedBytes
        _read += read;
        _end += written;
    }
}
