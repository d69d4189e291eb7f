using System;
using System.Buffers.Binary;
using System.IO;
using System.Text;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class PfmWriterTests
{
    [Fact]
    public void BytesFollowTheFormatExactly()
    {
        // 2x2 image, rows top to bottom: top row (1..6), bottom row (7..12).
        float[] rgb = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 };
        using var stream = new MemoryStream();
        PfmWriter.Write(stream, rgb, 2, 2);
        byte[] bytes = stream.ToArray();

        byte[] header = Encoding.ASCII.GetBytes("PF\n2 2\n-1.0\n");
        Assert.Equal(header, bytes.AsSpan(0, header.Length).ToArray());
        Assert.Equal(header.Length + 12 * 4, bytes.Length);
        // PFM stores the bottom row first, little-endian because the scale is negative.
        float[] expectedOrder = { 7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6 };
        for (int i = 0; i < 12; i++)
            Assert.Equal(expectedOrder[i], BinaryPrimitives.ReadSingleLittleEndian(bytes.AsSpan(header.Length + 4 * i)));
        // 7.0f little-endian is 00 00 E0 40: pins the byte order independently of BinaryPrimitives.
        Assert.Equal(new byte[] { 0x00, 0x00, 0xE0, 0x40 }, bytes.AsSpan(header.Length, 4).ToArray());
    }

    [Fact]
    public void FileRoundTripsBitExactlyIncludingSpecialValues()
    {
        using var dir = new TempDirectory();
        string path = dir.File("beauty.pfm");
        var random = new Random(5);
        int width = 7, height = 3;
        float[] rgb = new float[width * height * 3];
        for (int i = 0; i < rgb.Length; i++)
            rgb[i] = (float)(random.NextDouble() * 1e4 - 10);
        rgb[0] = float.NaN;
        rgb[1] = float.PositiveInfinity;
        rgb[2] = -0f;

        LinearImageWriter.Write(path, rgb, width, height);
        // The decoder itself: ImageLoader refuses non-finite samples as inputs (BrokenInputContentTests).
        var (pixels, w, h) = PfmReader.Decode(File.ReadAllBytes(path));

        Assert.Equal((width, height), (w, h));
        for (int i = 0; i < rgb.Length; i++)
            Assert.Equal(BitConverter.SingleToInt32Bits(rgb[i]), BitConverter.SingleToInt32Bits(pixels[i]));
        Assert.Equal(new[] { "beauty.pfm" }, dir.Entries());
    }

    [Fact]
    public void ReaderAcceptsBigEndianAndGreyscale()
    {
        // Hand-built big-endian greyscale 1x2 file: scale +1 means big-endian; bottom row (0.5) first, then top (2).
        byte[] header = Encoding.ASCII.GetBytes("Pf\n1 2\n1.0\n");
        byte[] data = new byte[header.Length + 8];
        header.CopyTo(data, 0);
        BinaryPrimitives.WriteSingleBigEndian(data.AsSpan(header.Length), 0.5f);
        BinaryPrimitives.WriteSingleBigEndian(data.AsSpan(header.Length + 4), 2f);

        var image = PfmReader.Decode(data);

        Assert.Equal(new float[] { 2, 2, 2, 0.5f, 0.5f, 0.5f }, image.Pixels);
    }

    [Fact]
    public void LengthMismatchIsRejected()
    {
        Assert.Throws<ArgumentException>(() => PfmWriter.Write(new MemoryStream(), new float[5], 1, 2));
    }
}
