using System;
using System.IO;
using System.Text;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class NpyWriterTests
{
    private static readonly byte[] Preamble = { 0x93, (byte)'N', (byte)'U', (byte)'M', (byte)'P', (byte)'Y', 0x01, 0x00 };

    [Fact]
    public void Float32TwoByThreeHeaderIsExact()
    {
        // Hand count: the dict text below is 59 characters; 8 (magic+version) + 2 (length) + 59 + 1 ('\n') = 70,
        // so 58 spaces pad it to 128 bytes, giving HEADER_LEN 118 = 0x76 ('v'), the familiar "NUMPY\x01\x00v\x00".
        byte[] expected = Concat(Preamble, new byte[] { 0x76, 0x00 },
            Encoding.ASCII.GetBytes("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }" + new string(' ', 58) + "\n"));

        byte[] file = NpyWriter.Encode<float>(new float[] { 0, 1, 2, 3, 4, 5 }, new[] { 2, 3 });

        Assert.Equal(128, expected.Length);
        Assert.Equal(expected, file.AsSpan(0, 128).ToArray());
        Assert.Equal(128 + 6 * 4, file.Length);
        // 1.0f little-endian is 00 00 80 3F.
        Assert.Equal(new byte[] { 0x00, 0x00, 0x80, 0x3F }, file.AsSpan(132, 4).ToArray());
    }

    [Fact]
    public void OneDimensionalShapeUsesPythonTupleSyntax()
    {
        // "(5,)": 57-character dict, 8 + 2 + 57 + 1 = 68, 60 spaces of padding, again 128 bytes in all.
        byte[] expected = Concat(Preamble, new byte[] { 0x76, 0x00 },
            Encoding.ASCII.GetBytes("{'descr': '|u1', 'fortran_order': False, 'shape': (5,), }" + new string(' ', 60) + "\n"),
            new byte[] { 10, 20, 30, 40, 250 });

        Assert.Equal(expected, NpyWriter.Encode<byte>(new byte[] { 10, 20, 30, 40, 250 }, new[] { 5 }));
    }

    [Theory]
    [InlineData(typeof(float), "<f4", 4)]
    [InlineData(typeof(double), "<f8", 8)]
    [InlineData(typeof(int), "<i4", 4)]
    [InlineData(typeof(byte), "|u1", 1)]
    [InlineData(typeof(uint), "<u4", 4)]
    public void EveryDtypeHasAlignedHeaderAndFullData(Type type, string descr, int itemSize)
    {
        int[] shape = { 3, 4, 5 };
        byte[] file = type == typeof(float) ? NpyWriter.Encode<float>(new float[60], shape)
            : type == typeof(double) ? NpyWriter.Encode<double>(new double[60], shape)
            : type == typeof(int) ? NpyWriter.Encode<int>(new int[60], shape)
            : type == typeof(byte) ? NpyWriter.Encode<byte>(new byte[60], shape)
            : NpyWriter.Encode<uint>(new uint[60], shape);

        int headerLength = file[8] | (file[9] << 8);
        Assert.Equal(0, (10 + headerLength) % 64);
        Assert.Equal(10 + headerLength + 60 * itemSize, file.Length);
        string dict = Encoding.ASCII.GetString(file, 10, headerLength);
        Assert.StartsWith($"{{'descr': '{descr}', 'fortran_order': False, 'shape': (3, 4, 5), }}", dict);
        Assert.EndsWith("\n", dict);
    }

    [Fact]
    public void ScalarHasEmptyShape()
    {
        byte[] file = NpyWriter.Encode<double>(new[] { 2.5 }, ReadOnlySpan<int>.Empty);
        Assert.Contains("'shape': (), }", Encoding.ASCII.GetString(file, 10, 118));
        Assert.Equal(128 + 8, file.Length);
    }

    [Fact]
    public void ShapeMustMatchDataLength()
    {
        Assert.Throws<ArgumentException>(() => NpyWriter.Encode<int>(new int[5], new[] { 2, 3 }));
        Assert.Throws<ArgumentException>(() => NpyWriter.Encode<int>(new int[0], new[] { -1, 0 }));
    }

    [Fact]
    public void UnsupportedTypeIsRejected()
    {
        Assert.Throws<NotSupportedException>(() => NpyWriter.Encode<short>(new short[1], new[] { 1 }));
    }

    [Fact]
    public void FileIsWrittenAtomicallyWithExactContent()
    {
        using var dir = new TempDirectory();
        string path = dir.File("depth.npy");
        int[] data = { -1, 2, int.MaxValue, 0 };
        NpyWriter.WriteFile(path, data, 2, 2);
        byte[] file = File.ReadAllBytes(path);
        Assert.Equal(NpyWriter.Encode<int>(data, new[] { 2, 2 }), file);
        Assert.Equal(new byte[] { 0xFF, 0xFF, 0xFF, 0xFF }, file.AsSpan(128, 4).ToArray()); // −1 in two's complement
        Assert.Equal(new[] { "depth.npy" }, dir.Entries());
    }

    private static byte[] Concat(params byte[][] parts)
    {
        using var buffer = new MemoryStream();
        foreach (byte[] part in parts)
            buffer.Write(part);
        return buffer.ToArray();
    }
}
