using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using XPrimeRay.SceneHost.Meshes;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Meshes;

/// <summary>
/// The block-decoding line cursor of the OBJ reader against the oracle it replaced: the whole text decoded to a string,
/// leading byte-order marks trimmed, split by StringReader.ReadLine. Texts are long enough that breaks, "\r\n" pairs,
/// multi-byte characters and long lines fall on the 65,536-character block boundaries.
/// </summary>
public class Utf8LineCursorTests
{
    private static List<string> Cursor(byte[] utf8)
    {
        var lines = new List<string>();
        var cursor = new Utf8LineCursor(utf8);
        while (cursor.Next(out ReadOnlySpan<char> line)) lines.Add(line.ToString());
        return lines;
    }

    private static List<string> Reader(byte[] utf8)
    {
        var lines = new List<string>();
        using var reader = new StringReader(Encoding.UTF8.GetString(utf8).TrimStart('\uFEFF'));
        for (string? line = reader.ReadLine(); line is not null; line = reader.ReadLine()) lines.Add(line);
        return lines;
    }

    [Theory]
    [InlineData("")]
    [InlineData("\n")]
    [InlineData("\uFEFF")]
    [InlineData("\uFEFF\uFEFFv 1 2 3\r\n")]
    [InlineData("a\r\nb\rc\n\nd")]
    [InlineData("trailing\r")]
    public void ShortTextsBreakAsStringReaderDoes(string text)
    {
        byte[] utf8 = Encoding.UTF8.GetBytes(text);
        Assert.Equal(Reader(utf8), Cursor(utf8));
    }

    [Theory]
    [InlineData(1)]
    [InlineData(2)]
    [InlineData(3)]
    public void LongRandomTextsBreakAsStringReaderDoes(int seed)
    {
        var rng = new Random(seed);
        string[] pieces = ["v 0.5 1.25 -3", "f 1 2 3", "\r\n", "\n", "\r", "é", "€", "𝄞", " ", "#", "\uFEFF"];
        var text = new StringBuilder(seed == 1 ? "\uFEFF" : "");
        while (text.Length < 1_000_000)
        {
            // Now and then a line longer than a whole block, which makes the buffer grow.
            if (rng.Next(40_000) == 0) text.Append('x', 70_000 + rng.Next(70_000));
            else text.Append(pieces[rng.Next(pieces.Length)]);
        }
        byte[] utf8 = Encoding.UTF8.GetBytes(text.ToString());
        List<string> expected = Reader(utf8);
        Assert.True(expected.Count > 10_000);
        Assert.Equal(expected, Cursor(utf8));
    }
}
