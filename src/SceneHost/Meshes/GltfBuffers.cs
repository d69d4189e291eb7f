using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;
using System.Runtime.InteropServices;
using System.Text.Json;
using XPrimeRay.RendererCore.Accel.Mesh;
using static XPrimeRay.SceneHost.Meshes.GltfJson;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// The binary side of <see cref="GltfFastReader"/>: buffers (a .glb's BIN chunk, an external file, or a base64 data URI),
/// buffer views and accessors. Covers what mesh exporters write for triangles: float VEC3 / VEC2 attributes and unsigned
/// byte, short or int indices, tightly packed or strided. A tightly packed accessor in a file is read straight from the
/// file into the result array, a strided one through one scratch copy of its range. Anything else — sparse or normalised
/// accessors, other component types, a view or accessor that overruns its buffer — declines, and SharpGLTF reads the file
/// and names the problem.
/// </summary>
internal sealed class GltfBuffers : IDisposable
{
    private const int Float = 5126, UnsignedByte = 5121, UnsignedShort = 5123, UnsignedInt = 5125;

    /// <summary>A buffer's bytes: in memory (a data URI), or <see cref="Length"/> bytes of a file from <see cref="Offset"/>.</summary>
    private readonly record struct Bytes(byte[]? Memory, GltfSource? File, long Offset, long Length);

    private readonly JsonElement[] _buffers, _views, _accessors;
    private readonly Bytes?[] _data;
    private readonly GltfSource _file;
    private readonly bool _isGlb;
    private readonly string _path;
    private readonly List<GltfSource> _opened = [];

    public GltfBuffers(JsonElement root, GltfSource file, bool isGlb, string path)
    {
        _buffers = Items(root, "buffers");
        _views = Items(root, "bufferViews");
        _accessors = Items(root, "accessors");
        _data = new Bytes?[_buffers.Length];
        _file = file;
        _isGlb = isGlb;
        _path = path;
    }

    /// <summary>Accessors in the file (for index checks of the JSON that names them).</summary>
    public int AccessorCount => _accessors.Length;

    /// <summary>A float VEC3 (<paramref name="dims"/> = 3) or VEC2 (2) accessor as x, y[, z] per element.</summary>
    public float[] Vectors(int accessor, int dims)
    {
        (Bytes buffer, long start, int count, int stride) = Elements(accessor, dims == 3 ? "VEC3" : "VEC2", Float, 4 * dims);
        float[] result = LargeArrays.Allocate<float>(dims * count); // every element written below; 2 MiB pages when large
        if (stride == 4 * dims) Copy(buffer, start, MemoryMarshal.AsBytes(result.AsSpan()));
        else
        {
            byte[] range = Range(buffer, start, count, stride, 4 * dims);
            for (int i = 0; i < count; i++)
                MemoryMarshal.Cast<byte, float>(range.AsSpan(i * stride, 4 * dims)).CopyTo(result.AsSpan(dims * i, dims));
        }
        return result;
    }

    /// <summary>An unsigned byte, short or int SCALAR accessor; 32-bit values keep their bits (≥ 2³¹ reads negative, as out of range).</summary>
    public int[] Indices(int accessor)
    {
        int componentType = (int)Integer(Accessor(accessor), "componentType", -1);
        int size = componentType switch { UnsignedByte => 1, UnsignedShort => 2, UnsignedInt => 4, _ => throw Decline("index component type") };
        (Bytes buffer, long start, int count, int stride) = Elements(accessor, "SCALAR", componentType, size);
        int[] result = LargeArrays.Allocate<int>(count); // every element written below; 2 MiB pages when large
        if (size == 4 && stride == 4) { Copy(buffer, start, MemoryMarshal.AsBytes(result.AsSpan())); return result; }
        byte[] range = Range(buffer, start, count, stride, size);
        for (int i = 0; i < count; i++)
        {
            ReadOnlySpan<byte> e = range.AsSpan(i * stride, size);
            result[i] = size == 1 ? e[0] : size == 2 ? BinaryPrimitives.ReadUInt16LittleEndian(e) : BinaryPrimitives.ReadInt32LittleEndian(e);
        }
        return result;
    }

    public void Dispose()
    {
        foreach (GltfSource s in _opened) s.Dispose();
    }

    private JsonElement Accessor(int accessor) => Object(_accessors[accessor], "accessor");

    /// <summary>Fills <paramref name="destination"/> from the buffer at <paramref name="start"/> (checked to lie inside it).</summary>
    private static void Copy(Bytes buffer, long start, Span<byte> destination)
    {
        if (buffer.Memory is { } m) m.AsSpan((int)start, destination.Length).CopyTo(destination);
        else buffer.File!.Read(buffer.Offset + start, destination);
    }

    /// <summary>The bytes of <paramref name="count"/> elements <paramref name="stride"/> apart, from the first's start to the last's end.</summary>
    private static byte[] Range(Bytes buffer, long start, int count, int stride, int elementSize)
    {
        byte[] range = GC.AllocateUninitializedArray<byte>(stride * (count - 1) + elementSize); // filled whole by Copy
        Copy(buffer, start, range);
        return range;
    }

    /// <summary>
    /// Where an accessor's first element lies in its buffer, and its count and stride, after checking its type, component
    /// type and count, and that every element lies inside its view and the view inside its buffer.
    /// </summary>
    private (Bytes Buffer, long Start, int Count, int Stride) Elements(int accessor, string type, int componentType, int elementSize)
    {
        if (!BitConverter.IsLittleEndian) throw Decline("big-endian host");
        JsonElement a = Accessor(accessor);
        if (Has(a, "sparse") || Has(a, "extensions")) throw Decline("sparse or extended accessor");
        if (a.TryGetProperty("normalized", out JsonElement norm) && norm.ValueKind != JsonValueKind.False) throw Decline("normalised accessor");
        if (String(a, "type") != type || Integer(a, "componentType", -1) != componentType) throw Decline("accessor type");
        long n = Integer(a, "count", -1);
        if (n < 1 || n > int.MaxValue / 16) throw Decline("accessor count");
        int viewIndex = Index(a, "bufferView", _views.Length);
        if (viewIndex < 0) throw Decline("accessor without a buffer view");
        long offset = Integer(a, "byteOffset", 0);
        int component = componentType == UnsignedByte ? 1 : componentType == UnsignedShort ? 2 : 4;
        if (offset % component != 0) throw Decline("misaligned accessor");

        JsonElement view = Object(_views[viewIndex], "buffer view");
        if (Has(view, "extensions")) throw Decline("extended buffer view");
        int bufferIndex = Index(view, "buffer", _buffers.Length);
        long viewOffset = Integer(view, "byteOffset", 0), viewLength = Integer(view, "byteLength", -1);
        long viewStride = Integer(view, "byteStride", 0);
        if (bufferIndex < 0 || viewLength < 1) throw Decline("buffer view");
        if (viewStride != 0 && (viewStride < elementSize || viewStride > 252 || viewStride % 4 != 0)) throw Decline("byte stride");
        int stride = viewStride == 0 ? elementSize : (int)viewStride;
        int count = (int)n;
        if (offset + (long)stride * (count - 1) + elementSize > viewLength) throw Decline("accessor overruns its buffer view");
        Bytes buffer = Buffer(bufferIndex);
        if (viewOffset + viewLength > buffer.Length) throw Decline("buffer view overruns its buffer");
        return (buffer, viewOffset + offset, count, stride);
    }

    /// <summary>A buffer (its declared byteLength of bytes), located once.</summary>
    private Bytes Buffer(int index)
    {
        if (_data[index] is { } known) return known;
        JsonElement b = Object(_buffers[index], "buffer");
        long length = Integer(b, "byteLength", -1);
        if (length < 1 || Has(b, "extensions")) throw Decline("buffer byteLength");
        string? uri = String(b, "uri");
        Bytes bytes = uri is null ? BinChunk(index)
            : uri.StartsWith("data:", StringComparison.OrdinalIgnoreCase) ? DataUri(uri)
            : External(uri);
        if (bytes.Length < length) throw Decline("buffer shorter than its byteLength");
        Bytes result = bytes with { Length = length };
        _data[index] = result;
        return result;
    }

    /// <summary>The .glb's BIN chunk, which only buffer 0 may use (glTF 2.0 §4.4.3.3); the preflight checked its bounds.</summary>
    private Bytes BinChunk(int index)
    {
        byte[] head = _file.Head;
        if (!_isGlb || index != 0) throw Decline("buffer without uri outside a .glb");
        long next = 20L + BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan(12));
        uint declared = BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan(8));
        if (next + 8 > declared || BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan((int)next + 4)) != 0x004E4942) throw Decline("no BIN chunk");
        uint length = BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan((int)next));
        return new Bytes(null, _file, next + 8, length);
    }

    /// <summary>An application/octet-stream or application/gltf-buffer base64 data URI (the two glTF 2.0 allows for buffers).</summary>
    private static Bytes DataUri(string uri)
    {
        const string Octet = "data:application/octet-stream;base64,", GltfBuffer = "data:application/gltf-buffer;base64,";
        string prefix = uri.StartsWith(Octet, StringComparison.Ordinal) ? Octet
            : uri.StartsWith(GltfBuffer, StringComparison.Ordinal) ? GltfBuffer
            : throw Decline("data URI media type");
        try
        {
            byte[] data = Convert.FromBase64String(uri[prefix.Length..]);
            return new Bytes(data, null, 0, data.Length);
        }
        catch (FormatException) { throw Decline("data URI is not base64"); }
    }

    /// <summary>An external buffer file, resolved and limited as the preflight resolved and checked it.</summary>
    private Bytes External(string uri)
    {
        string directory = Path.GetDirectoryName(Path.GetFullPath(_path)) ?? ".";
        string resolved = GltfPreflight.Resolve(directory, uri) ?? throw Decline("unusable uri");
        if (Files.ReferencePolicy.Violation(resolved, uri) is not null) throw Decline("uri outside the confinement");
        GltfSource source;
        try { source = GltfSource.OpenData(resolved, "glTF buffer"); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { throw Decline("buffer file unreadable"); }
        _opened.Add(source);
        return new Bytes(null, source, 0, source.Length);
    }
}
