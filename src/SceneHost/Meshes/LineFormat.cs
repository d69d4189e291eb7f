using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>Line-oriented helpers shared by the OBJ and MTL readers.</summary>
internal static class LineFormat
{
    /// <summary>The file's lines; a missing or unreadable file is a <see cref="MeshImportException"/> naming it.</summary>
    public static string[] ReadLines(string file, string what)
    {
        try
        {
            return File.ReadAllLines(file);
        }
        catch (Exception e) when (e is FileNotFoundException or DirectoryNotFoundException)
        {
            throw new MeshImportException(file, null, $"the {what} does not exist", e);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            throw new MeshImportException(file, null, $"cannot read the {what}: {e.Message}", e);
        }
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

    /// <summary>Everything after the keyword, trimmed: names and file names may contain spaces.</summary>
    public static string Rest(string line, string keyword)
    {
        int hash = line.IndexOf('#');
        if (hash >= 0) line = line[..hash];
        string trimmed = line.TrimStart();
        return trimmed.Length > keyword.Length ? trimmed[keyword.Length..].Trim() : "";
    }

    /// <summary>A finite number, or a <see cref="MeshImportException"/> at this line.</summary>
    public static float Finite(string token, string file, int line, string what)
    {
        if (!double.TryParse(token, NumberStyles.Float, CultureInfo.InvariantCulture, out double v))
            throw new MeshImportException(file, line, $"{what} '{token}' is not a number");
        if (!double.IsFinite(v) || !float.IsFinite((float)v))
            throw new MeshImportException(file, line, $"{what} '{token}' is not a finite number");
        return (float)v;
    }
}
