using System;
using System.Collections.Generic;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Images;

/// <summary>PngTextReader against the encoder's own chunks, and what it refuses: not a PNG, a truncated file, a bad chunk.</summary>
public class PngTextReaderTests
{
    private static byte[] Png() => PngEncoder.Encode(new byte[4 * 2 * 3], 4, 2, 3,
        [new("xprimeray.config_hash", "0123456789abcdef"), new("xprimeray.rows", "2/2"), new("Source", "a.json")]);

    [Fact]
    public void ReadsEveryTextEntryTheEncoderWrote()
    {
        IReadOnlyDictionary<string, string> text = PngTextReader.TryParse(Png())!;
        Assert.Equal(3, text.Count);
        Assert.Equal("0123456789abcdef", text["xprimeray.config_hash"]);
        Assert.Equal("2/2", text["xprimeray.rows"]);
        Assert.Equal("a.json", text["Source"]);
    }

    [Fact]
    public void RefusesWhatIsNotAWholePng()
    {
        byte[] png = Png();
        Assert.Null(PngTextReader.TryParse(png.AsSpan(0, png.Length - 12))); // IEND cut off: an image still being written
        Assert.Null(PngTextReader.TryParse("not a png at all"u8));
        byte[] bad = (byte[])png.Clone();
        bad[8] = 0x7F; // the first chunk's length now runs past the end of the file
        Assert.Null(PngTextReader.TryParse(bad));
        Assert.Null(PngTextReader.TryRead("/nonexistent/xprimeray.png"));
    }
}
