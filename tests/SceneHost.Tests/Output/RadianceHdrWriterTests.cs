using System;
using System.IO;
using StbImageSharp;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class RadianceHdrWriterTests
{
    [Theory]
    [InlineData(300, 3)]    // run-length encoded scanlines, runs longer than 127 and literals longer than 128
    [InlineData(8, 2)]      // smallest RLE width
    [InlineData(5, 1)]      // flat scanline (too narrow for RLE); one row only, see FlatFilesRoundTripThroughOwnReader
    public void StbImageSharpDecodesWithinRgbeQuantisation(int width, int height)
    {
        float[] rgb = MakeImage(width, height);
        using var stream = new MemoryStream();
        RadianceHdrWriter.Write(stream, rgb, width, height);

        var decoded = ImageResultFloat.FromMemory(stream.ToArray(), ColorComponents.RedGreenBlue);

        Assert.Equal((width, height), (decoded.Width, decoded.Height));
        AssertWithinQuantisation(rgb, decoded.Data);
    }

    [Theory]
    [InlineData(5, 4)]
    [InlineData(1, 3)]
    public void FlatFilesRoundTripThroughOwnReader(int width, int height)
    {
        // StbImageSharp 2.30.16 decodes only the first row of flat files (its port never resets the column index),
        // so multi-row flat files are checked with our reader, whose RLE path is cross-checked against stb below.
        float[] rgb = MakeImage(width, height);
        using var stream = new MemoryStream();
        RadianceHdrWriter.Write(stream, rgb, width, height);
        const int headerBytes = 45; // "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y h +X w\n" with one-digit h and w
        Assert.Equal(headerBytes + 4 * width * height, stream.Length);

        var decoded = RadianceHdrReader.Decode(stream.ToArray());

        Assert.Equal((width, height), (decoded.Width, decoded.Height));
        AssertWithinQuantisation(rgb, decoded.Pixels);
    }

    [Fact]
    public void OwnReaderAgreesExactlyWithStbOnRleFiles()
    {
        float[] rgb = MakeImage(300, 3);
        using var stream = new MemoryStream();
        RadianceHdrWriter.Write(stream, rgb, 300, 3);
        byte[] file = stream.ToArray();
        Assert.Equal(ImageResultFloat.FromMemory(file, ColorComponents.RedGreenBlue).Data, RadianceHdrReader.Decode(file).Pixels);
    }

    [Fact]
    public void OwnReaderHandlesOldStyleRunsAndBottomUpOrder()
    {
        // Hand-built 4x2 "+Y" file (bottom row first). Bottom row: pixel A then (1,1,1,3) = A three more times.
        // Top row: flat B, C, B, C. A = (128,0,0,129) = (1,0,0); B = (0,128,0,130) = (0,2,0); C = (64,64,64,128) = (0.25,0.25,0.25).
        byte[] header = System.Text.Encoding.ASCII.GetBytes("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 2 +X 4\n");
        byte[] pixels = { 128, 0, 0, 129, 1, 1, 1, 3, 0, 128, 0, 130, 64, 64, 64, 128, 0, 128, 0, 130, 64, 64, 64, 128 };
        byte[] file = new byte[header.Length + pixels.Length];
        header.CopyTo(file, 0);
        pixels.CopyTo(file, header.Length);

        var image = RadianceHdrReader.Decode(file);

        float[] b = { 0, 2, 0 }, c = { 0.25f, 0.25f, 0.25f }, a = { 1, 0, 0 };
        float[] expected = [.. b, .. c, .. b, .. c, .. a, .. a, .. a, .. a];
        Assert.Equal(expected, image.Pixels);
    }

    private static void AssertWithinQuantisation(float[] original, float[] decoded)
    {
        for (int p = 0; p < original.Length / 3; p++)
        {
            float max = Math.Max(original[3 * p], Math.Max(original[3 * p + 1], original[3 * p + 2]));
            for (int c = 0; c < 3; c++)
            {
                float expected = original[3 * p + c], actual = decoded[3 * p + c];
                // RGBE keeps 8 mantissa bits against a shared exponent 2^e > max >= 2^(e-1), and the encoder truncates,
                // so each channel lands in (v - 2^(e-8), v]: error below max/128 (<= 0.78 % of the brightest channel).
                // Decoders rebuild mantissa * 2^(e-136) exactly in float, so no extra slack is needed; black stays black.
                Assert.True(actual <= expected, $"pixel {p} channel {c}: {actual} > {expected}");
                Assert.True(expected - actual < max / 128f || expected == actual, $"pixel {p} channel {c}: {actual} vs {expected}");
            }
        }
    }

    [Fact]
    public void RleActuallyCompressesFlatRegions()
    {
        // A constant 300-wide row is 3 runs (127+127+46) in each of 4 channel planes instead of 1200 flat bytes: proves the RLE path ran.
        float[] rgb = new float[300 * 3];
        Array.Fill(rgb, 0.25f);
        using var stream = new MemoryStream();
        RadianceHdrWriter.Write(stream, rgb, 300, 1);
        const int headerLength = 47; // "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 300\n"
        Assert.Equal(headerLength + 4 + 4 * 3 * 2, stream.Length);
        var decoded = ImageResultFloat.FromMemory(stream.ToArray(), ColorComponents.RedGreenBlue);
        Assert.All(decoded.Data, v => Assert.Equal(0.25f, v)); // 0.25 is a power of two: exact in RGBE
    }

    [Fact]
    public void SpecialValuesAreSanitised()
    {
        Span<byte> rgbe = stackalloc byte[4];
        RadianceHdrWriter.ToRgbe(float.NaN, -5f, 0f, rgbe);
        Assert.Equal(new byte[] { 0, 0, 0, 0 }, rgbe.ToArray());
        RadianceHdrWriter.ToRgbe(float.PositiveInfinity, 1f, 0f, rgbe);
        Assert.Equal(new byte[] { 255, 0, 0, 255 }, rgbe.ToArray()); // largest representable: 255 · 2^(127−8)
        // 1.0 = 0.5 · 2^1 → mantissa 128, exponent byte 129 (Ward's reference encoding).
        RadianceHdrWriter.ToRgbe(1f, 0.5f, 0f, rgbe);
        Assert.Equal(new byte[] { 128, 64, 0, 129 }, rgbe.ToArray());
    }

    [Fact]
    public void HdrExtensionIsDispatchedCaseInsensitively()
    {
        using var dir = new TempDirectory();
        string path = dir.File("env.HDR");
        float[] rgb = MakeImage(9, 2);
        LinearImageWriter.Write(path, rgb, 9, 2);
        Assert.StartsWith("#?RADIANCE", File.ReadAllText(path).Substring(0, 10));
        Assert.Equal(new[] { "env.HDR" }, dir.Entries());
    }

    [Fact]
    public void UnsupportedExtensionIsRejectedWithoutWriting()
    {
        using var dir = new TempDirectory();
        var ex = Assert.Throws<OutputException>(() => LinearImageWriter.Write(dir.File("out.exr"), new float[3], 1, 1));
        Assert.Contains(".exr", ex.Message);
        Assert.Empty(dir.Entries());
    }

    private static float[] MakeImage(int width, int height)
    {
        var random = new Random(11);
        float[] rgb = new float[width * height * 3];
        for (int i = 0; i < rgb.Length; i++)
        {
            int x = (i / 3) % width;
            // Wide images: left 140 pixels constant (long runs); elsewhere wide-dynamic-range noise (literals) with some black.
            rgb[i] = width > 140 && x < 140 ? 0.75f : x % 17 == 3 ? 0f : (float)Math.Pow(10, random.NextDouble() * 8 - 4);
        }
        return rgb;
    }
}
