using System;
using System.Text;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class Crc32Tests
{
    [Fact]
    public void StandardCheckValue()
    {
        // The published check value of CRC-32/ISO-HDLC (the PNG/zlib CRC) for the ASCII digits 1..9.
        Assert.Equal(0xCBF43926u, Crc32.Compute(Encoding.ASCII.GetBytes("123456789")));
    }

    [Fact]
    public void TableVersionMatchesBitwiseDefinitionOnRandomData()
    {
        var random = new Random(12345);
        for (int length = 0; length < 300; length += 7)
        {
            byte[] data = new byte[length];
            random.NextBytes(data);
            Assert.Equal(PngTestChunks.BitwiseCrc(data), Crc32.Compute(data));
        }
    }

    [Fact]
    public void IncrementalEqualsOneShot()
    {
        byte[] data = Encoding.ASCII.GetBytes("IDATsome bytes that are split in two");
        uint register = Crc32.Update(Crc32.Start, data.AsSpan(0, 4));
        register = Crc32.Update(register, data.AsSpan(4));
        Assert.Equal(Crc32.Compute(data), Crc32.Finish(register));
    }
}
