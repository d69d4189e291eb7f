using System;
using System.Buffers.Binary;
using System.IO;
using System.Runtime.InteropServices;
using System.Text.Json;
using static XPrimeRay.SceneHost.Meshes.GltfJson;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// The binary side of <see cref="GltfFastReader"/>: buffers (a .glb's BIN chunk, an external file, or a base64 data URI),
/// buffer views and accessors, read straight from their bytes (spans over the buffer, one copy into the result array).
/// Covers what mesh exporters write for triangles: float VEC3 / VEC2 attributes and unsigned byte, short or int indices,
/// tightly packed or strided. Anything else — sparse or normalised accessors, other component types, a view or accessor
/// that overruns its buffer — declines, and SharpGLTF reads the file and names the problem.
/// </summary>
internal sealed class GltfBuffers
{
    private const int Float = 5126, UnsignedByte = 5121, UnsignedShort = 5123, UnsignedInt = 5125;

    private readonly JsonElement[] _buffers, _views, _accessors;
    private readonly ReadOnlyMemory<byte>?[] _data;
    private readonly byte[] _file;
    private readonly bool _isGlb;
    private readonly string _path;

    public GltfBuffers(JsonElement root, byte[] file, bool isGlb, string path)
    {
        _buffers = Items(root, "buffers");
        _views = Items(root, "bufferViews");
        _accessors = Items(root, "accessors");
        _data = new ReadOnlyMemory<byte>?[_buffers.Length];
        _file = file;
        _isGlb = isGlb;
        _path = path;
    }

    /// <summary>Accessors in the file (for index checks of the JSON that names them).</summary>
    public int AccessorCount => _accessors.Length;

    /// <summary>A float VEC3 (<paramref name="dims"/> = 3) or VEC2 (2) accessor as x, y[, z] per element.</summary>
    public float[] Vectors(int accessor, int dims)
    {
        ReadOnlySpan<byte> bytes = Elements(accessor, dims == 3 ? "VEC3" : "VEC2", Float, 4 * dims, out int count, out int stride);
        float[] result = GC.AllocateUninitializedArray<float>(dims * count); // every element written below
        if (stride == 4 * dims) MemoryMarshal.Cast<byte, float>(bytes[..(4 * dims * count)]).CopyTo(result);
        else
            for (int i = 0; i < count; i++)
                MemoryMarshal.Cast<byte, float>(bytes.Slice(i * stride, 4 * dims)).CopyTo(result.AsSpan(dims * i, dims));
        return result;
    }

    /// <summary>An unsigned byte, short or int SCALAR accessor; 32-bit values keep their bits (≥ 2³¹ reads negative, as out of range).</summary>
    public int[] Indices(int accessor)
    {
        int componentType = (int)Integer(Accessor(accessor), "componentType", -1);
        int size = componentType switch { UnsignedByte => 1, UnsignedShort => 2, UnsignedInt => 4, _ => throw Decline("index component type") };
        ReadOnlySpan<byte> bytes = Elements(accessor, "SCALAR", componentType, size, out int count, out int stride);
        int[] result = GC.AllocateUninitializedArray<int>(count); // every element written below
        if (size == 4 && stride == 4) MemoryMarshal.Cast<byte, int>(bytes[..(4 * count)]).CopyTo(result);
        else if (size == 2 && stride == 2)
        {
            ReadOnlySpan<ushort> u = MemoryMarshal.Cast<byte, ushort>(bytes[..(2 * count)]);
            for (int i = 0; i < count; i++) result[i] = u[i];
        }
        else
            for (int i = 0; i < count; i++)
            {
                ReadOnlySpan<byte> e = bytes.Slice(i * stride, size);
                result[i] = size == 1 ? e[0] : size == 2 ? BinaryPrimitives.ReadUInt16LittleEndian(e) : BinaryPrimitives.ReadInt32LittleEndian(e);
            }
        return result;
    }

    private JsonElement Accessor(int accessor) => Object(_accessors[accessor], "accessor");

    /// <summary>
    /// The bytes from an accessor's first element to the end of its buffer view, after checking its type, component type,
    /// count and that every element lies inside the view and the view inside its buffer.
    /// </summary>
    private ReadOnlySpan<byte> Elements(int accessor, string type, int componentType, int elementSize, out int count, out int stride)
    {
        if (!BitConverter.IsLittleEndian) throw Decline("big-endian host");
        JsonElement a = Accessor(accessor);
        if (Has(a, "sparse") || Has(a, "extensions")) throw Decline("sparse or extended accessor");
        if (a.TryGetProperty("normalized", out JsonElement norm) && norm.ValueKind != JsonValueKind.False) throw Decline("normalised accessor");
        if (String(a, "type") != type || Integer(a, "componentType", -1) != componentType) throw Decline("accessor type");
        long n = Integer(a, "count", -1);
        if (n < 1 || n > int.MaxValue / 4) throw Decline("accessor count");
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
        stride = viewStride == 0 ? elementSize : (int)viewStride;
        count = (int)n;
        if (offset + (long)stride * (count - 1) + elementSize > viewLength) throw Decline("accessor overruns its buffer view");
        ReadOnlyMemory<byte> buffer = Buffer(bufferIndex);
        if (viewOffset + viewLength > buffer.Length) throw Decline("buffer view overruns its buffer");
        return buffer.Span.Slice((int)(viewOffset + offset), (int)(viewLength - offset));
    }

    /// <summary>A buffer's bytes (its declared byteLength of them), loaded once.</summary>
    private ReadOnlyMemory<byte> Buffer(int index)
    {
        if (_data[index] is { } loaded) return loaded;
        JsonElement b = Object(_buffers[index], "buffer");
        long length = Integer(b, "byteLength", -1);
        if (length < 1 || Has(b, "extensions")) throw Decline("buffer byteLength");
        string? uri = String(b, "uri");
        ReadOnlyMemory<byte> bytes = uri is null ? BinChunk(index)
            : uri.StartsWith("data:", StringComparison.OrdinalIgnoreCase) ? DataUri(uri)
            : External(uri);
        if (bytes.Length < length) throw Decline("buffer shorter than its byteLength");
        ReadOnlyMemory<byte> result = bytes[..(int)length];
        _data[index] = result;
        return result;
    }

    /// <summary>The .glb's BIN chunk, which only buffer 0 may use (glTF 2.0 §4.4.3.3); the preflight checked its bounds.</summary>
    private ReadOnlyMemory<byte> BinChunk(int index)
    {
        if (!_isGlb || index != 0) throw Decline("buffer without uri outside a .glb");
        long next = 20L + BinaryPrimitives.ReadUInt32LittleEndian(_file.AsSpan(12));
        uint declared = BinaryPrimitives.ReadUInt32LittleEndian(_file.AsSpan(8));
        if (next + 8 > declared || BinaryPrimitives.ReadUInt32LittleEndian(_file.AsSpan((int)next + 4)) != 0x004E4942) throw Decline("no BIN chunk");
        uint length = BinaryPrimitives.ReadUInt32LittleEndian(_file.AsSpan((int)next));
        return _file.AsMemory((int)next + 8, (int)length);
    }

    /// <summary>An application/octet-stream or application/gltf-buffer base64 data URI (the two glTF 2.0 allows for buffers).</summary>
    private static byte[] DataUri(string uri)
    {
        const string Octet = "data:application/octet-stream;base64,", GltfBuffer = "data:application/gltf-buffer;base64,";
        string prefix = uri.StartsWith(Octet, StringComparison.Ordinal) ? Octet
            : uri.StartsWith(GltfBuffer, StringComparison.Ordinal) ? GltfBuffer
            : throw Decline("data URI media type");
        try { return Convert.FromBase64String(uri[prefix.Length..]); }
        catch (FormatException) { throw Decline("data URI is not base64"); }
    }

    /// <summary>An external buffer file, resolved and limited as the preflight resolved and checked it.</summary>
    private byte[] External(string uri)
    {
        string directory = Path.GetDirectoryName(Path.GetFullPath(_path)) ?? ".";
        string resolved = GltfPreflight.Resolve(directory, uri) ?? throw Decline("unusable uri");
        if (Files.ReferencePolicy.Violation(resolved, uri) is not null) throw Decline("uri outside the confinement");
        try { return Files.InputFile.ReadAllBytes(resolved, Files.InputLimits.MeshFileBytes, "glTF buffer"); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { throw Decline("buffer file unreadable"); }
    }
}
