using System;
using System.Collections.Generic;
using System.IO;
using XPrimeRay.SceneHost.Meshes;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Meshes;

/// <summary>The OBJ reader's allocation-free line breaking against the oracle it replaced: StringReader.ReadLine.</summary>
public class LineCursorTests
{
    private static List<string> Cursor(string text)
    {
        var lines = new List<string>();
        var cursor = new LineCursor(text);
        while (cursor.Next(out ReadOnlySpan<char> line)) lines.Add(line.ToString());
        return lines;
    }

    private static List<string> Reader(string text)
    {
        var lines = new List<string>();
        using var reader = new StringReader(text);
        for (string? line = reader.ReadLine(); line is not null; line = reader.ReadLine()) lines.Add(line);
        return lines;
    }

    [Theory]
    [InlineData("")]
    [InlineData("\n")]
    [InlineData("v 1 2 3")]
    [InlineData("v 1 2 3\n")]
    [InlineData("a\r\nb\rc\n\nd")]
    [InlineData("\r\r\n\n\r")]
    [InlineData("trailing\r")]
    public void BreaksLinesAsStringReaderDoes(string text) => Assert.Equal(Reader(text), Cursor(text));

    [Fact]
    public void RandomMixturesOfBreaksMatchStringReader()
    {
        var rng = new Random(11);
        const string alphabet = "ab \t\r\n#/";
        for (int n = 0; n < 2000; n++)
        {
            char[] chars = new char[rng.Next(0, 24)];
            for (int i = 0; i < chars.Length; i++) chars[i] = alphabet[rng.Next(alphabet.Length)];
            string text = new(chars);
            Assert.Equal(Reader(text), Cursor(text));
        }
    }

    [Theory]
    [InlineData("f  1/2/3   4//6\t7 ")]
    [InlineData("   ")]
    [InlineData("usemtl  glass with spaces ")]
    public void TokensMatchTheSplittingTokenizer(string line)
    {
        var tokens = new List<string>();
        ReadOnlySpan<char> rest = line;
        for (ReadOnlySpan<char> t = LineFormat.NextToken(ref rest); !t.IsEmpty; t = LineFormat.NextToken(ref rest)) tokens.Add(t.ToString());
        Assert.Equal(LineFormat.Tokens(line), tokens);
    }
}
