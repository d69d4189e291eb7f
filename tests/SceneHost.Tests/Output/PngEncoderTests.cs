using System;
using System.Collections.Generic;
using System.Linq;
using System.Text;
using StbImageSharp;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class PngEncoderTests
{
    /// <summary>Images that make different filters win: noise, horizontal and vertical ramps, a 2-D ramp, mixed.</summary>
    public static IEnumerable<object[]> Images()
    {
        foreach (int channels in new[] { 3, 4 })
        {
            yield return new object[] { "noise", 17, 9, channels };
            yield return new object[] { "hramp", 40, 6, channels };
            yield return new object[] { "vramp", 40, 6, channels };
            yield return new object[] { "diag", 33, 33, channels };
            yield return new object[] { "mixed", 64, 48, channels };
            yield return new object[] { "noise", 1, 1, channels };
            yield return new object[] { "mixed", 1, 20, channels };
        }
    }

    [Theory]
    [MemberData(nameof(Images))]
    public void StbImageSharpDecodesExactPixels(string kind, int width, int height, int channels)
    {
        byte[] pixels = MakeImage(kind, width, height, channels);
        byte[] png = PngEncoder.Encode(pixels, width, height, channels);

        var decoded = ImageResult.FromMemory(png, channels == 4 ? ColorComponents.RedGreenBlueAlpha : ColorComponents.RedGreenBlue);

        Assert.Equal(width, decoded.Width);
        Assert.Equal(height, decoded.Height);
        Assert.Equal(channels == 4 ? ColorComponents.RedGreenBlueAlpha : ColorComponents.RedGreenBlue, decoded.SourceComp);
        Assert.Equal(pixels, decoded.Data);
    }

    [Fact]
    public void AllFiveFilterTypesAreExercisedAcrossTestImages()
    {
        // Round-trip exactness above only proves each filter correct if each filter was actually chosen somewhere.
        var used = new HashSet<byte>();
        foreach (object[] image in Images())
        {
            var (kind, width, height, channels) = ((string)image[0], (int)image[1], (int)image[2], (int)image[3]);
            byte[] png = PngEncoder.Encode(MakeImage(kind, width, height, channels), width, height, channels);
            used.UnionWith(PngTestChunks.RowFilterTypes(png, width * channels, height));
        }
        Assert.Equal(new byte[] { 0, 1, 2, 3, 4 }, used.OrderBy(t => t).ToArray());
    }

    [Fact]
    public void EveryChunkCrcMatchesIndependentBitwiseCrc()
    {
        var text = new[] { new KeyValuePair<string, string>("Software", "xPRIMEray") };
        byte[] png = PngEncoder.Encode(MakeImage("mixed", 64, 48, 3), 64, 48, 3, text);
        var chunks = PngTestChunks.Parse(png);

        Assert.Equal("IHDR", chunks[0].Type);
        Assert.Equal("IEND", chunks[^1].Type);
        Assert.Empty(chunks[^1].Data);
        foreach (var chunk in chunks)
            Assert.Equal(PngTestChunks.ChunkCrc(chunk), chunk.StoredCrc);
    }

    [Fact]
    public void HeaderDescribesEightBitTruecolour()
    {
        var ihdr = PngTestChunks.Parse(PngEncoder.Encode(new byte[2 * 3 * 4], 2, 3, 4))[0];
        // width 2, height 3 (big-endian), depth 8, colour type 6 (RGBA), deflate, adaptive filtering, no interlace.
        Assert.Equal(new byte[] { 0, 0, 0, 2, 0, 0, 0, 3, 8, 6, 0, 0, 0 }, ihdr.Data);
    }

    [Fact]
    public void TextMetadataIsStoredInTextChunks()
    {
        var text = new[]
        {
            new KeyValuePair<string, string>("Software", "xPRIMEray 0.1"),
            new KeyValuePair<string, string>("Comment", "seed=42 café"),  // é is Latin-1: stays tEXt
            new KeyValuePair<string, string>("Scene", "λ-lens.json"),      // λ is not: becomes iTXt (UTF-8)
        };
        var chunks = PngTestChunks.Parse(PngEncoder.Encode(new byte[3], 1, 1, 3, text));

        string[] tEXt = chunks.Where(c => c.Type == "tEXt").Select(c => Encoding.Latin1.GetString(c.Data)).ToArray();
        Assert.Equal(new[] { "Software\0xPRIMEray 0.1", "Comment\0seed=42 café" }, tEXt);
        var iTXt = Assert.Single(chunks, c => c.Type == "iTXt");
        Assert.Equal(Encoding.UTF8.GetBytes("Scene\0\0\0\0\0λ-lens.json"), iTXt.Data);
        // Text chunks must precede image data for readers that stop early; they sit between IHDR and IDAT.
        int firstIdat = chunks.FindIndex(c => c.Type == "IDAT");
        Assert.True(chunks.FindLastIndex(c => c.Type is "tEXt" or "iTXt") < firstIdat);
    }

    [Theory]
    [InlineData("")]
    [InlineData(" lead")]
    [InlineData("trail ")]
    [InlineData("dou  ble")]
    [InlineData("nul\0key")]
    [InlineData("ключ")]
    public void InvalidKeywordsAreRejected(string key)
    {
        var text = new[] { new KeyValuePair<string, string>(key, "v") };
        Assert.Throws<ArgumentException>(() => PngEncoder.Encode(new byte[3], 1, 1, 3, text));
    }

    [Fact]
    public void KeywordLengthLimitIs79()
    {
        PngEncoder.Encode(new byte[3], 1, 1, 3, new[] { new KeyValuePair<string, string>(new string('k', 79), "v") });
        Assert.Throws<ArgumentException>(() =>
            PngEncoder.Encode(new byte[3], 1, 1, 3, new[] { new KeyValuePair<string, string>(new string('k', 80), "v") }));
    }

    [Fact]
    public void IdenticalInputGivesIdenticalBytes()
    {
        var text = new[] { new KeyValuePair<string, string>("Software", "xPRIMEray") };
        byte[] a = PngEncoder.Encode(MakeImage("mixed", 64, 48, 4), 64, 48, 4, text);
        byte[] b = PngEncoder.Encode(MakeImage("mixed", 64, 48, 4), 64, 48, 4, text);
        Assert.Equal(a, b);
    }

    [Theory]
    [InlineData(0, 1, 3, 0)]
    [InlineData(1, 1, 2, 2)]
    [InlineData(2, 2, 3, 11)]
    public void BadArgumentsAreRejected(int width, int height, int channels, int length)
    {
        Assert.Throws<ArgumentException>(() => PngEncoder.Encode(new byte[length], width, height, channels));
    }

    internal static byte[] MakeImage(string kind, int width, int height, int channels)
    {
        byte[] pixels = new byte[width * height * channels];
        var random = new Random(7);
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++)
                for (int c = 0; c < channels; c++)
                {
                    int v = kind switch
                    {
                        "noise" => random.Next(256),
                        "hramp" => x * 5 + c * 40,
                        "vramp" => y * 37 + c * 11,
                        "diag" => x * 3 + y * 7 + c * 50,
                        _ => ((x / 8 + y / 8) % 2 == 0 ? x * y : random.Next(256)) + c * 31,
                    };
                    pixels[(y * width + x) * channels + c] = (byte)v;
                }
        return pixels;
    }
}
