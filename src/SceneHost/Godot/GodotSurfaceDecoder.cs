using System;
using System.Buffers.Binary;
using System.Collections.Generic;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// Decodes one saved ArrayMesh surface — the dictionary Godot 4 writes in a .tscn's <c>_surfaces = [{ … }]</c>:
/// <c>format</c>, <c>primitive</c>, <c>vertex_count</c>, <c>vertex_data</c>/<c>attribute_data</c>/<c>index_data</c> as
/// <c>PackedByteArray</c> (byte list or base64 string), <c>index_count</c>, <c>aabb</c>, <c>material</c>.
/// </summary>
/// <remarks>
/// The layout is that of Godot 4.2+ (format version 1, bit 35), little-endian: the vertex buffer holds every
/// position (float32 × 3; with ARRAY_FLAG_COMPRESS_ATTRIBUTES unorm16 × 4 scaled into the AABB), then every
/// normal/tangent pair (octahedral unorm16 × 2 each); the attribute buffer holds per vertex colour (RGBA8), UV
/// (float32 × 2, or unorm16 × 2 when compressed), UV2 and custom channels; indices are uint16 when the surface has
/// at most 65 536 vertices, else uint32. Compressed surfaces keep their positions and UVs but not their normals
/// (Godot packs those as an axis–angle frame; shading falls back to face normals), and older format versions,
/// 2D surfaces, blend shapes and LODs are reported, not decoded.
/// </remarks>
internal static class GodotSurfaceDecoder
{
    private const ulong FormatVertex = 1, FormatNormal = 1 << 1, FormatTangent = 1 << 2, FormatColor = 1 << 3, FormatUv = 1 << 4,
        FormatUv2 = 1 << 5, FormatIndex = 1 << 12;
    private const int CustomBase = 13, CustomBits = 3, FirstCustom = 6;
    private const ulong Use2D = 1UL << 25, CompressAttributes = 1UL << 29;
    private const int VersionShift = 35;
    private const ulong VersionMask = 0xFF;
    private const ulong CurrentVersion = 1;

    /// <summary>The surface, or null (reported) when it cannot be decoded.</summary>
    public static GodotMeshSurface? Decode(object? entry, string who, Action<string> warn)
    {
        if (entry is not Dictionary<object, object?> d) { warn($"{who}: a _surfaces entry is not a dictionary; skipped"); return null; }
        ulong format = (ulong)Number(d, "format", -1);
        int primitive = (int)Number(d, "primitive", -1), count = (int)Number(d, "vertex_count", -1);
        if (Number(d, "format", -1) < 0 || primitive < 0 || count <= 0)
        {
            warn($"{who}: a surface lacks format, primitive or vertex_count; skipped");
            return null;
        }
        ulong version = (format >> VersionShift) & VersionMask;
        if (version != CurrentVersion)
        {
            warn($"{who}: surface format version {version} is not Godot 4.2+'s ({CurrentVersion}); re-save the scene in Godot 4.4; skipped");
            return null;
        }
        if ((format & Use2D) != 0 || (format & FormatVertex) == 0) { warn($"{who}: a 2D or vertex-less surface is skipped"); return null; }
        if (d.ContainsKey("blend_shapes")) warn($"{who}: blend shapes are ignored (the base shape is rendered)");
        bool compressed = (format & CompressAttributes) != 0;
        if (Bytes(d, "vertex_data", who, warn) is not { } vertex) return null;

        int positionSize = compressed ? 8 : 12;
        int normalSize = ((format & FormatNormal) != 0 ? 4 : 0) + ((format & FormatTangent) != 0 && !compressed ? 4 : 0);
        if (vertex.Length < (positionSize + normalSize) * count) { warn($"{who}: vertex_data holds {vertex.Length} bytes, fewer than {count} vertices need; skipped"); return null; }
        double[] box = Aabb(d);
        if (compressed && box.Length != 6) { warn($"{who}: a compressed surface needs its aabb; skipped"); return null; }

        float[] positions = new float[3 * count];
        for (int v = 0; v < count; v++)
            for (int k = 0; k < 3; k++)
                positions[3 * v + k] = compressed
                    ? (float)(BinaryPrimitives.ReadUInt16LittleEndian(vertex.AsSpan(v * 8 + 2 * k)) / 65535.0 * box[3 + k] + box[k])
                    : BinaryPrimitives.ReadSingleLittleEndian(vertex.AsSpan(v * 12 + 4 * k));

        float[] normals = [];
        if ((format & FormatNormal) != 0)
        {
            if (compressed) warn($"{who}: compressed normals are not decoded; shading uses face normals");
            else
            {
                normals = new float[3 * count];
                int start = positionSize * count;
                for (int v = 0; v < count; v++)
                {
                    ReadOnlySpan<byte> n = vertex.AsSpan(start + v * normalSize);
                    OctahedronDecode(BinaryPrimitives.ReadUInt16LittleEndian(n) / 65535.0, BinaryPrimitives.ReadUInt16LittleEndian(n[2..]) / 65535.0, normals.AsSpan(3 * v));
                }
            }
        }

        float[] uvs = [];
        if ((format & FormatUv) != 0 && Bytes(d, "attribute_data", who, warn) is { } attributes)
        {
            int uvOffset = (format & FormatColor) != 0 ? 4 : 0, uvSize = compressed ? 4 : 8;
            int stride = uvOffset + uvSize + ((format & FormatUv2) != 0 ? uvSize : 0) + CustomStride(format);
            double[] scale = UvScale(d);
            if (attributes.Length < stride * count) warn($"{who}: attribute_data is shorter than {count} vertices need; UVs ignored");
            else
            {
                uvs = new float[2 * count];
                for (int v = 0; v < count; v++)
                    for (int k = 0; k < 2; k++)
                    {
                        int at = v * stride + uvOffset;
                        double u = compressed ? BinaryPrimitives.ReadUInt16LittleEndian(attributes.AsSpan(at + 2 * k)) / 65535.0
                                              : BinaryPrimitives.ReadSingleLittleEndian(attributes.AsSpan(at + 4 * k));
                        // Compressed UVs outside [0, 1] are stored relative to uv_scale (zero: not rescaled).
                        if (compressed && scale.Length == 4 && (scale[0] != 0 || scale[1] != 0)) u = (u - 0.5) * scale[k];
                        uvs[2 * v + k] = (float)u;
                    }
            }
        }

        int[] indices = [];
        if ((format & FormatIndex) != 0)
        {
            int indexCount = (int)Number(d, "index_count", 0);
            int size = count <= 1 << 16 ? 2 : 4;
            if (Bytes(d, "index_data", who, warn) is not { } raw || raw.Length < size * indexCount) { warn($"{who}: index_data is missing or short; skipped"); return null; }
            indices = new int[indexCount];
            for (int i = 0; i < indexCount; i++)
            {
                int index = size == 2 ? BinaryPrimitives.ReadUInt16LittleEndian(raw.AsSpan(2 * i)) : BinaryPrimitives.ReadInt32LittleEndian(raw.AsSpan(4 * i));
                if ((uint)index >= (uint)count) { warn($"{who}: index {index} is out of range (vertex_count {count}); skipped"); return null; }
                indices[i] = index;
            }
        }
        return new GodotMeshSurface(primitive, positions, indices, normals, uvs, d.GetValueOrDefault("material") as GodotResource);
    }

    /// <summary>Godot's octahedral unit-vector decoding of a point of [0, 1]².</summary>
    internal static void OctahedronDecode(double x, double y, Span<float> into)
    {
        double fx = 2 * x - 1, fy = 2 * y - 1, fz = 1 - Math.Abs(fx) - Math.Abs(fy);
        double t = Math.Clamp(-fz, 0, 1);
        fx += fx >= 0 ? -t : t;
        fy += fy >= 0 ? -t : t;
        double len = Math.Sqrt(fx * fx + fy * fy + fz * fz);
        into[0] = (float)(fx / len); into[1] = (float)(fy / len); into[2] = (float)(fz / len);
    }

    /// <summary>Bytes per vertex of the custom channels, which follow the UVs in the attribute buffer.</summary>
    private static int CustomStride(ulong format)
    {
        int total = 0;
        for (int c = 0; c < 4; c++)
        {
            if ((format & (1UL << (FirstCustom + c))) == 0) continue;
            // ARRAY_CUSTOM_RGBA8_UNORM, RGBA8_SNORM, RG_HALF, RGBA_HALF, R_FLOAT, RG_FLOAT, RGB_FLOAT, RGBA_FLOAT.
            int type = (int)((format >> (CustomBase + CustomBits * c)) & 7);
            total += type switch { 0 or 1 or 2 => 4, 3 => 8, _ => 4 * (type - 3) };
        }
        return total;
    }

    private static double Number(Dictionary<object, object?> d, string key, double fallback) => d.GetValueOrDefault(key) is double v ? v : fallback;

    private static double[] Aabb(Dictionary<object, object?> d) => Doubles(d.GetValueOrDefault("aabb"), "AABB", 6);

    private static double[] UvScale(Dictionary<object, object?> d) => Doubles(d.GetValueOrDefault("uv_scale"), "Vector4", 4);

    private static double[] Doubles(object? v, string constructor, int n)
    {
        if (v is not GodotCall c || c.Name != constructor || c.Arguments.Count != n) return [];
        double[] r = new double[n];
        for (int i = 0; i < n; i++) { if (c.Arguments[i] is not double x) return []; r[i] = x; }
        return r;
    }

    /// <summary>A <c>PackedByteArray(…)</c> as bytes: Godot writes either the byte values or one base64 string.</summary>
    private static byte[]? Bytes(Dictionary<object, object?> d, string key, string who, Action<string> warn)
    {
        if (d.GetValueOrDefault(key) is not GodotCall { Name: "PackedByteArray" } c) return null;
        if (c.Arguments is [string base64])
        {
            try { return Convert.FromBase64String(base64); }
            catch (FormatException) { warn($"{who}: {key} is not valid base64"); return null; }
        }
        byte[] bytes = new byte[c.Arguments.Count];
        for (int i = 0; i < bytes.Length; i++)
        {
            if (c.Arguments[i] is not double b || b < 0 || b > 255 || b != Math.Floor(b)) { warn($"{who}: {key} holds a value that is not a byte"); return null; }
            bytes[i] = (byte)b;
        }
        return bytes;
    }
}
