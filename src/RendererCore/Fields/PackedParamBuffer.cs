using System;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Contiguous field parameters in 8-float blocks (charter §5.1), one block per field, addressed by
/// <c>FieldEntitySOA.ParamOffset</c>. Float storage keeps the buffer GPU-friendly; evaluation widens to double.
/// </summary>
public sealed class PackedParamBuffer
{
    /// <summary>Floats per field block.</summary>
    public const int BlockSize = 8;
    public const int RInner = 0, ROuter = 1, Amplitude = 2, A = 3, B = 4, C = 5, ProfileRadius = 6, Reserved = 7;

    private readonly float[] _data;

    public PackedParamBuffer(float[] data)
    {
        if (data.Length % BlockSize != 0) throw new ArgumentException("Length must be a multiple of the block size.", nameof(data));
        _data = data;
    }

    public static PackedParamBuffer Empty { get; } = new(Array.Empty<float>());

    /// <summary>Number of blocks.</summary>
    public int BlockCount => _data.Length / BlockSize;

    /// <summary>Read-only view of all floats.</summary>
    public ReadOnlySpan<float> Data => _data;

    /// <summary>Parameter <paramref name="slot"/> of the block at float offset <paramref name="offset"/>.</summary>
    public double Get(int offset, int slot) => _data[offset + slot];

    internal float[] RawArray => _data;
}
