using System.Collections.Generic;
using System.IO;
using System.Text;
using XPrimeRay.SceneHost.Tests.Output;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>The tEXt chunks of a PNG as keyword → text (Latin-1, as the PNG spec defines them).</summary>
internal static class PngText
{
    /// <summary>Every chunk as type and data, the <c>xprimeray.command_line</c> text left out: what two renders of the
    /// same scene and settings share when their command lines differ (another --threads, another output path).</summary>
    public static List<string> ChunksBesidesCommandLine(string path) => ChunksBesidesCommandLine(File.ReadAllBytes(path));

    /// <inheritdoc cref="ChunksBesidesCommandLine(string)"/>
    public static List<string> ChunksBesidesCommandLine(byte[] png)
    {
        var list = new List<string>();
        foreach (PngTestChunks.Chunk chunk in PngTestChunks.Parse(png))
            if (!(chunk.Type is "tEXt" or "iTXt" && Encoding.Latin1.GetString(chunk.Data).StartsWith("xprimeray.command_line\0", System.StringComparison.Ordinal)))
                list.Add(chunk.Type + ":" + System.Convert.ToHexString(chunk.Data));
        return list;
    }

    public static Dictionary<string, string> Read(string path)
    {
        var map = new Dictionary<string, string>();
        foreach (PngTestChunks.Chunk chunk in PngTestChunks.Parse(File.ReadAllBytes(path)))
        {
            if (chunk.Type != "tEXt") continue;
            int nul = System.Array.IndexOf(chunk.Data, (byte)0);
            if (nul <= 0) throw new InvalidDataException("tEXt chunk without a keyword separator");
            map[Encoding.Latin1.GetString(chunk.Data, 0, nul)] = Encoding.Latin1.GetString(chunk.Data, nul + 1, chunk.Data.Length - nul - 1);
        }
        return map;
    }
}
