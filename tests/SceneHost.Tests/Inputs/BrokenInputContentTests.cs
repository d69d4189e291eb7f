using System;
using System.Buffers.Binary;
using System.IO;
using System.Linq;
using System.Text;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Meshes;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Tests.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Inputs;

/// <summary>Mesh and image files whose content is broken in ways that used to import as nothing or decode into trouble.</summary>
public class BrokenInputContentTests
{
    [Fact]
    public void BinaryObjIsAnErrorAtItsFirstBadByte()
    {
        using var dir = new TempDirectory();
        string path = dir.File("mesh.obj");
        byte[] bytes = [.. "v 0 0 0\nv 1 0 0\n"u8, 0x7F, 0x45, 0x4C, 0x46, 0x02, 0x00, 0x01];
        File.WriteAllBytes(path, bytes);

        var e = Assert.Throws<MeshImportException>(() => MeshImporter.Import(path));

        Assert.Equal(3, e.Line);
        Assert.Equal($"byte {Array.IndexOf(bytes, (byte)0)} is NUL: this is not a text OBJ file (binary or damaged)", e.Problem);
    }

    [Fact]
    public void ObjWithInvalidUtf8IsAnError()
    {
        using var dir = new TempDirectory();
        string path = dir.File("mesh.obj");
        File.WriteAllBytes(path, [.. "v 0 0 0\n# caf"u8, 0xE9, .. "\nf 1 1 1\n"u8]);
        var e = Assert.Throws<MeshImportException>(() => MeshImporter.Import(path));
        Assert.Equal((2, "byte 13 is not UTF-8: this is not a text OBJ file (binary or damaged)"), (e.Line ?? 0, e.Problem));
    }

    [Fact]
    public void ObjWithoutFacesIsAnErrorNotAnEmptyMesh()
    {
        using var dir = new TempDirectory();
        string path = dir.File("cut.obj");
        File.WriteAllText(path, "# exported\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"); // truncated before its faces
        var e = Assert.Throws<MeshImportException>(() => MeshImporter.Import(path));
        Assert.StartsWith("the file has no faces (3 vertices, 4 lines, 0 statements not understood)", e.Problem);
    }

    [Fact]
    public void ObjMessagesNameTheLineButNotTheTextFound()
    {
        using var dir = new TempDirectory();
        string path = dir.File("secret.obj");
        File.WriteAllText(path, "v 0 0 0\nv root:x:0:0 0 0\n");
        var e = Assert.Throws<MeshImportException>(() => MeshImporter.Import(path));
        Assert.Equal(2, e.Line);
        Assert.DoesNotContain("root", e.Message);
    }

    [Fact]
    public void NaNInAFloatImageIsRefusedWithItsPixel()
    {
        using var dir = new TempDirectory();
        const int w = 3, h = 2;
        float[] rgb = new float[w * h * 3];
        rgb[((1 * w) + 2) * 3 + 1] = float.NaN;    // pixel (2, 1), green
        PfmWriter.WriteFile(dir.File("sky.pfm"), rgb, w, h);
        rgb[((1 * w) + 2) * 3 + 1] = 0;
        rgb[0] = float.PositiveInfinity;           // pixel (0, 0), red
        PfmWriter.WriteFile(dir.File("sun.pfm"), rgb, w, h);

        var nan = Assert.Throws<ImageLoadException>(() => ImageLoader.Load(dir.File("sky.pfm")));
        var inf = Assert.Throws<ImageLoadException>(() => ImageLoader.Load(dir.File("sun.pfm")));

        Assert.Equal("sample G of pixel (2, 1) (column, row from the top left) is NaN; every sample must be finite", nan.Reason);
        Assert.Equal("sample R of pixel (0, 0) (column, row from the top left) is Infinity; every sample must be finite", inf.Reason);
    }

    [Fact]
    public void PngHeaderClaimingAHugeImageIsRefusedBeforeDecoding()
    {
        // A real 2 × 2 PNG whose IHDR claims 12000 × 12000 (decoders skip the CRC): a few dozen bytes that would make a
        // decoder allocate 432 MB of bytes and 1.7 GB of floats.
        byte[] png = File.ReadAllBytes(Meshes.MeshFixtures.Path("tex2x2.png"));
        BinaryPrimitives.WriteInt32BigEndian(png.AsSpan(16), 12000);
        BinaryPrimitives.WriteInt32BigEndian(png.AsSpan(20), 12000);

        var e = Assert.Throws<ImageLoadException>(() => ImageLoader.Decode(png, "huge.png"));

        Assert.Equal("not a decodable image (the image is 12000x12000, more than the 134217728 pixels an image may have)", e.Reason);
    }

    [Fact]
    public void DecoderMessagesStayOnOneLine()
    {
        byte[] png = File.ReadAllBytes(Meshes.MeshFixtures.Path("tex2x2.png"))[..40]; // cut inside the first chunk after IHDR
        var e = Assert.Throws<ImageLoadException>(() => ImageLoader.Decode(png, "cut.png"));
        Assert.DoesNotContain(e.Reason, c => char.IsControl(c));
    }
}
