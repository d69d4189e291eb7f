using System;
using System.Buffers.Binary;
using System.Globalization;
using System.IO;
using System.Runtime.InteropServices;
using System.Text;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// NumPy .npy format version 1.0 writer for C-order arrays of float32, float64, int32, uint8 or uint32
/// of any shape (including 0-d). The header is padded with spaces and a final '\n' so that the data
/// starts at a multiple of 64 bytes, as numpy itself does.
/// </summary>
public static class NpyWriter
{
    private static readonly byte[] Magic = { 0x93, (byte)'N', (byte)'U', (byte)'M', (byte)'P', (byte)'Y', 1, 0 };
    private const int Alignment = 64;

    /// <summary>The numpy dtype string for <typeparamref name="T"/>: '&lt;f4', '&lt;f8', '&lt;i4', '|u1' or '&lt;u4'.</summary>
    /// <exception cref="NotSupportedException">Any other element type.</exception>
    public static string DescrOf<T>() where T : unmanaged =>
        typeof(T) == typeof(float) ? "<f4" :
        typeof(T) == typeof(double) ? "<f8" :
        typeof(T) == typeof(int) ? "<i4" :
        typeof(T) == typeof(byte) ? "|u1" :
        typeof(T) == typeof(uint) ? "<u4" :
        throw new NotSupportedException($"NPY element type {typeof(T).Name} is not supported (float, double, int, byte, uint).");

    /// <summary>The complete header (magic, version, length, padded dict) for an array of <typeparamref name="T"/> with <paramref name="shape"/>.</summary>
    public static byte[] Header<T>(ReadOnlySpan<int> shape) where T : unmanaged
    {
        var dict = new StringBuilder();
        dict.Append("{'descr': '").Append(DescrOf<T>()).Append("', 'fortran_order': False, 'shape': (");
        for (int i = 0; i < shape.Length; i++)
        {
            if (shape[i] < 0)
                throw new ArgumentException($"NPY shape dimension {i} is negative ({shape[i]}).", nameof(shape));
            if (i > 0) dict.Append(", ");
            dict.Append(shape[i].ToString(CultureInfo.InvariantCulture));
        }
        if (shape.Length == 1) dict.Append(','); // Python's one-element tuple
        dict.Append("), }");

        int unpadded = Magic.Length + 2 + dict.Length + 1; // + the terminating '\n'
        int padding = (Alignment - unpadded % Alignment) % Alignment;
        dict.Append(' ', padding).Append('\n');
        if (dict.Length > ushort.MaxValue)
            throw new ArgumentException($"NPY v1.0 header would be {dict.Length} bytes (max {ushort.MaxValue}); shape has too many dimensions.", nameof(shape));

        byte[] header = new byte[Magic.Length + 2 + dict.Length];
        Magic.CopyTo(header, 0);
        BinaryPrimitives.WriteUInt16LittleEndian(header.AsSpan(Magic.Length), (ushort)dict.Length);
        Encoding.ASCII.GetBytes(dict.ToString(), header.AsSpan(Magic.Length + 2));
        return header;
    }

    /// <summary>Writes header and little-endian data to <paramref name="stream"/>; data length must equal the product of <paramref name="shape"/>.</summary>
    public static void Write<T>(Stream stream, ReadOnlySpan<T> data, ReadOnlySpan<int> shape) where T : unmanaged
    {
        ArgumentNullException.ThrowIfNull(stream);
        RequireMatchingLength(data.Length, shape);
        stream.Write(Header<T>(shape));
        if (!BitConverter.IsLittleEndian)
            throw new PlatformNotSupportedException("NPY writer assumes a little-endian host.");
        stream.Write(MemoryMarshal.AsBytes(data));
    }

    /// <summary>Header and data as one byte array.</summary>
    public static byte[] Encode<T>(ReadOnlySpan<T> data, ReadOnlySpan<int> shape) where T : unmanaged
    {
        using var buffer = new MemoryStream();
        Write(buffer, data, shape);
        return buffer.ToArray();
    }

    /// <summary>Writes a .npy file atomically.</summary>
    public static void WriteFile<T>(string path, T[] data, params int[] shape) where T : unmanaged
    {
        ArgumentNullException.ThrowIfNull(data);
        ArgumentNullException.ThrowIfNull(shape);
        RequireMatchingLength(data.Length, shape);
        _ = Header<T>(shape); // fail on a bad dtype or shape before touching the file system
        AtomicFileWriter.Write(path, stream => Write<T>(stream, data, shape));
    }

    private static void RequireMatchingLength(int length, ReadOnlySpan<int> shape)
    {
        long count = 1;
        foreach (int dimension in shape)
        {
            if (dimension < 0)
                throw new ArgumentException($"NPY shape has a negative dimension ({dimension}).", nameof(shape));
            count = checked(count * dimension);
        }
        if (count != length)
            throw new ArgumentException($"NPY data has {length} elements but shape ({string.Join(", ", shape.ToArray())}) needs {count}.", nameof(shape));
    }
}
