using System;
using System.IO;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Tests.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Images;

public class ImageLoaderTests
{
    [Fact]
    public void PngIsDecodedFromSrgbToLinear()
    {
        using var dir = new TempDirectory();
        string path = dir.File("bg.png");
        // One pixel per interesting code: black, the last linear-toe code (10), mid (128), white, and codes across the range.
        byte[] codes = { 0, 10, 128, 255, 1, 11, 64, 200, 254 };
        PngEncoder.WriteFile(path, codes, 3, 1, 3);

        var image = ImageLoader.Load(path);

        Assert.Equal((3, 1), (image.Width, image.Height));
        for (int i = 0; i < codes.Length; i++)
        {
            double c = codes[i] / 255.0;
            // Closed-form IEC 61966-2-1 decode, written out here independently of SrgbTransfer.
            double expected = c <= 0.04045 ? c / 12.92 : Math.Pow((c + 0.055) / 1.055, 2.4);
            // Stored as float: allow float rounding of a value ≤ 1 (half an ulp ≈ 6e-8).
            Assert.Equal(expected, image.Pixels[i], 6e-8);
        }
    }

    [Fact]
    public void RgbaPngDropsAlpha()
    {
        using var dir = new TempDirectory();
        string path = dir.File("a.png");
        PngEncoder.WriteFile(path, new byte[] { 255, 0, 255, 7 }, 1, 1, 4);
        Assert.Equal(new float[] { 1, 0, 1 }, ImageLoader.Load(path).Pixels);
    }

    [Fact]
    public void HdrIsLoadedAsLinearWithoutGamma()
    {
        using var dir = new TempDirectory();
        string path = dir.File("sky.hdr");
        // Powers of two are exact in RGBE, so the loader must return them unchanged (no sRGB or gamma applied).
        float[] rgb = { 0.25f, 4f, 1f, 16f, 0.5f, 2f };
        LinearImageWriter.Write(path, rgb, 2, 1);
        Assert.Equal(rgb, ImageLoader.Load(path).Pixels);
    }

    [Fact]
    public void MissingFileNamesPathAndReason()
    {
        using var dir = new TempDirectory();
        string path = dir.File("nope.jpg");
        var ex = Assert.Throws<ImageLoadException>(() => ImageLoader.Load(path));
        Assert.Contains(path, ex.Message);
        Assert.Contains("not found", ex.Message);
    }

    [Fact]
    public void GarbageFileNamesPathAndReason()
    {
        using var dir = new TempDirectory();
        string path = dir.File("fake.png");
        File.WriteAllText(path, "this is not an image at all, just text");
        var ex = Assert.Throws<ImageLoadException>(() => ImageLoader.Load(path));
        Assert.Contains(path, ex.Message);
        Assert.Contains("not a decodable image", ex.Message);
    }

    [Fact]
    public void TruncatedPngIsReportedNotCrashed()
    {
        using var dir = new TempDirectory();
        string path = dir.File("cut.png");
        byte[] png = PngEncoder.Encode(PngEncoderTests.MakeImage("noise", 32, 32, 3), 32, 32, 3);
        File.WriteAllBytes(path, png.AsSpan(0, png.Length / 2).ToArray());
        var ex = Assert.Throws<ImageLoadException>(() => ImageLoader.Load(path));
        Assert.Contains(path, ex.Message);
    }

    [Fact]
    public void EmptyFileAndDirectoryAreReported()
    {
        using var dir = new TempDirectory();
        string empty = dir.File("empty.png");
        File.WriteAllBytes(empty, Array.Empty<byte>());
        Assert.Contains("empty", Assert.Throws<ImageLoadException>(() => ImageLoader.Load(empty)).Message);
        Assert.Throws<ImageLoadException>(() => ImageLoader.Load(dir.Path));
    }
}
