using System;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

/// <summary>
/// <see cref="FitsWriter"/> and <see cref="FitsCards"/> checked with astropy.io.fits (Debian's python3-astropy), a reader
/// that shares no code with them: it verifies the file against the standard, and the data and cards are compared with
/// what was written.
/// </summary>
public class FitsWriterTests
{
    private const int W = 23, H = 11;

    // A value with everything a card must escape or split: quotes, a line break, a backslash, non-ASCII, and more than
    // the 68 characters one card holds, with a doubled quote right where a CONTINUE card would split it.
    private const string Awkward = "it's \"quoted\"\nline two \\ back-slash, é, " + "and a long tail to need several CONTINUE cards: 0123456789 0123456789 0123456789'";

    private const string Script = """
        import sys, numpy as np
        from astropy.io import fits
        path, rgb_path, steps_path, term_path, w, h = sys.argv[1:7]
        w, h = int(w), int(h)
        hdul = fits.open(path)
        hdul.verify('exception')
        assert [x.name for x in hdul] == ['PRIMARY', 'steps', 'termination'], [x.name for x in hdul]
        rgb = np.fromfile(rgb_path, dtype='<f4').reshape(h, w, 3)
        prim = hdul[0].data
        assert prim.shape == (3, h, w) and prim.dtype.kind == 'f' and prim.dtype.itemsize == 4, (prim.shape, prim.dtype)
        # FITS row 1 is the bottom row: flip to compare with the top-first film.
        for c in range(3):
            assert np.array_equal(prim[c][::-1], rgb[:, :, c]), c
        steps = np.fromfile(steps_path, dtype='<i4').reshape(h, w)
        assert hdul[1].data.dtype.kind == 'i' and np.array_equal(hdul[1].data[::-1], steps)
        term = np.fromfile(term_path, dtype='u1').reshape(h, w)
        assert hdul[2].data.dtype == np.uint8 and np.array_equal(hdul[2].data[::-1], term)
        hd = hdul[0].header
        assert hd['PLANE1'] == 'R' and hd['PLANE3'] == 'B'
        assert hd['XPRIMERAY.CONFIG_HASH'] == '0123456789abcdef', hd['XPRIMERAY.CONFIG_HASH']
        sys.stdout.write(hd['XPRIMERAY.AWKWARD'])
        """;

    [SkippableFact]
    public void AstropyReadsImageExtensionsAndLongCards()
    {
        string python = ExternalTool.RequireAstropy();
        using var dir = new TempDirectory();
        float[] rgb = Enumerable.Range(0, 3 * W * H).Select(i => MathF.Cos(i * 0.3f) * (1 + i)).ToArray();
        int[] steps = Enumerable.Range(0, W * H).Select(p => p * 97 - 50).ToArray();
        byte[] termination = Enumerable.Range(0, W * H).Select(p => (byte)(p % 251)).ToArray();
        var cards = new FitsCards();
        cards.String("xprimeray.config_hash", "0123456789abcdef");
        cards.String("xprimeray.awkward", Awkward);
        var primary = new FitsImage("", [new("R", SampleType.Float, rgb, 3, 0), new("G", SampleType.Float, rgb, 3, 1), new("B", SampleType.Float, rgb, 3, 2)], cards);
        using (var f = File.Create(dir.File("image.fits")))
            FitsWriter.Write(f, W, H, primary, [new FitsImage("steps", [new("steps", SampleType.UInt, steps)]), new FitsImage("termination", [new("termination", SampleType.UInt, termination)])]);
        Assert.Equal(0, new FileInfo(dir.File("image.fits")).Length % FitsWriter.BlockBytes);

        File.WriteAllBytes(dir.File("rgb.raw"), rgb.SelectMany(BitConverter.GetBytes).ToArray());
        File.WriteAllBytes(dir.File("steps.raw"), steps.SelectMany(BitConverter.GetBytes).ToArray());
        File.WriteAllBytes(dir.File("term.raw"), termination);
        File.WriteAllText(dir.File("check.py"), Script);
        ToolResult r = ExternalTool.Run(python, dir.File("check.py"), dir.File("image.fits"), dir.File("rgb.raw"), dir.File("steps.raw"), dir.File("term.raw"), $"{W}", $"{H}");
        Assert.True(r.ExitCode == 0, r.ToString());
        // FITS headers hold printable ASCII only: the rest comes back as FitsCards' \uXXXX escapes, which undo exactly.
        Assert.Equal(Awkward, System.Text.RegularExpressions.Regex.Unescape(r.StdOut));
    }

    [Fact]
    public void EveryCardIsEightyCharactersAndTheHeaderEndsInEnd()
    {
        var cards = new FitsCards();
        cards.String("xprimeray.awkward", Awkward);
        cards.Integer("NAXIS", 2, "axes");
        byte[] block = cards.ToBlock();
        Assert.Equal(FitsWriter.BlockBytes, block.Length);
        Assert.All(cards.Cards, c => Assert.Equal(80, c.Length));
        Assert.All(block, b => Assert.InRange(b, (byte)' ', (byte)'~'));
        Assert.Equal("END", System.Text.Encoding.ASCII.GetString(block, 80 * cards.Cards.Count, 80).TrimEnd());
        Assert.Throws<ArgumentException>(() => cards.Integer("lower", 1));
    }
}
