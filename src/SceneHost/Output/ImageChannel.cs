using System;

namespace XPrimeRay.SceneHost.Output;

/// <summary>How a channel's samples are stored in a file that holds several typed channels (OpenEXR, FITS).</summary>
public enum SampleType : byte
{
    /// <summary>32-bit unsigned integer (EXR UINT). FITS stores the film's element type instead (<see cref="FitsImage"/>): the
    /// film's counts are int[] or byte[], whose values fit BITPIX 32 and 8 without FITS' unsigned-offset convention.</summary>
    UInt,
    /// <summary>IEEE 754 binary16 (EXR HALF), round to nearest even; beyond ±65504 it becomes ±∞.</summary>
    Half,
    /// <summary>IEEE 754 binary32.</summary>
    Float,
}

/// <summary>
/// One channel of an image: element <c>(y · width + x) · Stride + Offset</c> of <see cref="Data"/> (a float[], int[] or
/// byte[] of the film) for pixel (x, y), row 0 at the top, written as <see cref="Type"/>.
/// </summary>
public sealed record ImageChannel(string Name, SampleType Type, Array Data, int Stride = 1, int Offset = 0)
{
    /// <summary>The sample of pixel index <paramref name="pixel"/> widened to double (exact for every source type).</summary>
    public double Value(int pixel) => Data switch
    {
        float[] f => f[pixel * Stride + Offset],
        int[] i => i[pixel * Stride + Offset],
        byte[] b => b[pixel * Stride + Offset],
        _ => throw new NotSupportedException($"channel '{Name}' holds {Data.GetType().Name}; float[], int[] or byte[] expected."),
    };
}
