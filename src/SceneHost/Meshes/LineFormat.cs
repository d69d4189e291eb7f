using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using XPrimeRay.SceneHost.Files;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>Line-oriented helpers shared by the OBJ and MTL readers.</summary>
internal static class LineFormat
{
    /// <summary>
    /// The file's lines; a missing, unreadable, oversized or binary file is a <see cref="MeshImportException"/> naming it.
    /// OBJ and MTL are text: a NUL byte or a byte that is not UTF-8 means a binary or damaged file, which would otherwise
    /// read as an empty mesh (every unknown statement is skipped).
    /// </summary>
    public static string[] ReadLines(string file, string what)
    {
        using var reader = new StringReader(ReadText(file, what));
        var lines = new List<string>();
        for (string? line = reader.ReadLine(); line is not null; line = reader.ReadLine()) lines.Add(line);
        return lines.ToArray();
    }

    /// <summary>
    /// The file's text, checked as <see cref="ReadLines"/> checks it, with a leading byte-order mark dropped; read its
    /// lines with a <see cref="LineCursor"/>, which breaks them where <see cref="ReadLines"/> does.
    /// </summary>
    public static string ReadText(string file, string what) =>
        System.Text.Encoding.UTF8.GetString(ReadCheckedBytes(file, what)).TrimStart('\uFEFF');

    /// <summary>
    /// The file's bytes, checked as <see cref="ReadLines"/> checks them (valid UTF-8, no NUL); read their lines with a
    /// <see cref="Utf8LineCursor"/>, which breaks them where <see cref="ReadLines"/> does.
    /// </summary>
    public static byte[] ReadCheckedBytes(string file, string what)
    {
        byte[] bytes;
        try
        {
            bytes = InputFile.ReadAllBytes(file, InputLimits.MeshFileBytes, what);
        }
        catch (Exception e) when (e is FileNotFoundException or DirectoryNotFoundException)
        {
            throw new MeshImportException(file, null, $"the {what} does not exist", e);
        }
        catch (InputFileException e)
        {
            throw new MeshImportException(file, null, e.Message, e);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            throw new MeshImportException(file, null, $"cannot read the {what}: {e.Message}", e);
        }
        long bad = Array.IndexOf(bytes, (byte)0);
        if (bad < 0) bad = Utf8Text.FirstInvalidByte(bytes);
        if (bad >= 0)
            throw new MeshImportException(file, LineOf(bytes, bad), $"byte {bad} is {(bytes[bad] == 0 ? "NUL" : "not UTF-8")}: this is not a text {what} (binary or damaged)");
        return bytes;
    }

    private static int LineOf(byte[] bytes, long offset)
    {
        int line = 1;
        for (long i = 0; i < offset; i++) if (bytes[i] == (byte)'\n') line++;
        return line;
    }

    /// <summary>Whitespace-separated tokens of a line with any <c>#</c> comment removed.</summary>
    public static List<string> Tokens(string line)
    {
        int hash = line.IndexOf('#');
        if (hash >= 0) line = line[..hash];
        var tokens = new List<string>();
        foreach (string t in line.Split((char[]?)null, StringSplitOptions.RemoveEmptyEntries)) tokens.Add(t);
        return tokens;
    }

    /// <summary>The line before any <c>#</c> comment.</summary>
    public static ReadOnlySpan<char> WithoutComment(ReadOnlySpan<char> line)
    {
        int hash = line.IndexOf('#');
        return hash >= 0 ? line[..hash] : line;
    }

    /// <summary>
    /// The next whitespace-separated token of <paramref name="rest"/> (empty when none is left), advancing past it; the
    /// same tokens as <see cref="Tokens"/>, without allocating.
    /// </summary>
    public static ReadOnlySpan<char> NextToken(ref ReadOnlySpan<char> rest)
    {
        int start = 0;
        while (start < rest.Length && char.IsWhiteSpace(rest[start])) start++;
        int end = start;
        while (end < rest.Length && !char.IsWhiteSpace(rest[end])) end++;
        ReadOnlySpan<char> token = rest[start..end];
        rest = rest[end..];
        return token;
    }

    /// <summary>Everything after the keyword, trimmed: names and file names may contain spaces.</summary>
    public static string Rest(string line, string keyword)
    {
        int hash = line.IndexOf('#');
        if (hash >= 0) line = line[..hash];
        string trimmed = line.TrimStart();
        return trimmed.Length > keyword.Length ? trimmed[keyword.Length..].Trim() : "";
    }

    /// <summary>A finite number, or a <see cref="MeshImportException"/> at this line.</summary>
    public static float Finite(string token, string file, int line, string what) => Finite(token.AsSpan(), file, line, what);

    /// <inheritdoc cref="Finite(string, string, int, string)"/>
    public static float Finite(ReadOnlySpan<char> token, string file, int line, string what)
    {
        if (!double.TryParse(token, NumberStyles.Float, CultureInfo.InvariantCulture, out double v))
            throw new MeshImportException(file, line, $"{what} is not a number");
        // Messages name the line and the parsed value, never the raw text: a referenced file's bytes stay out of them.
        if (!double.IsFinite(v) || !float.IsFinite((float)v))
            throw new MeshImportException(file, line, string.Create(CultureInfo.InvariantCulture, $"{what} {v:R} is not a finite number{(double.IsFinite(v) ? " in single precision" : "")}"));
        return (float)v;
    }
}
