using System.Collections.Generic;
using System.IO;
using System.Text;
using XPrimeRay.SceneHost.Tests.Output;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>The tEXt chunks of a PNG as keyword → text (Latin-1, as the PNG spec defines them).</summary>
internal static class PngText
{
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
