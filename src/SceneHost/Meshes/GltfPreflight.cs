using System;
using System.Buffers.Binary;
using System.IO;
using System.Text.Json;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// Checks a glTF file's container and references before SharpGLTF reads it, so the common breakages get
/// messages that name the element: a truncated or malformed .glb, malformed JSON (line and column), and
/// missing or short external buffers and images.
/// </summary>
internal static class GltfPreflight
{
    private const uint GlbMagic = 0x46546C67;      // "glTF"
    private const uint JsonChunk = 0x4E4F534A;     // "JSON"
    private const uint BinChunk = 0x004E4942;      // "BIN\0"

    /// <summary>
    /// The JSON text of a .gltf, or of a .glb's JSON chunk, from <paramref name="head"/> (the whole file, or a .glb's
    /// <see cref="GltfSource.Head"/>) and the file's length.
    /// </summary>
    public static ReadOnlyMemory<byte> Json(byte[] head, long fileLength, string path, out bool isGlb)
    {
        isGlb = head.Length >= 4 && BinaryPrimitives.ReadUInt32LittleEndian(head) == GlbMagic;
        if (!isGlb)
        {
            if (path.EndsWith(".glb", StringComparison.OrdinalIgnoreCase))
                throw new MeshImportException(path, null, "not a binary glTF: the file does not start with 'glTF'");
            return head;
        }
        if (fileLength < 20)
            throw new MeshImportException(path, null, $"truncated .glb: {fileLength} bytes, less than the 12-byte header and one chunk header");
        uint version = BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan(4));
        if (version != 2)
            throw new MeshImportException(path, null, $"glTF container version {version} is not supported (only 2)");
        uint declared = BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan(8));
        if (declared > fileLength)
            throw new MeshImportException(path, null, $"truncated .glb: the header declares {declared} bytes but the file has {fileLength}");
        uint jsonLength = BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan(12));
        uint jsonType = BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan(16));
        if (jsonType != JsonChunk)
            throw new MeshImportException(path, null, "malformed .glb: the first chunk is not the JSON chunk");
        if (20L + jsonLength > declared)
            throw new MeshImportException(path, null, $"truncated .glb: the JSON chunk declares {jsonLength} bytes but only {declared - 20} follow");
        long next = 20L + jsonLength;
        if (next + 8 <= declared) // then the head holds the BIN chunk's header: it has 28 + jsonLength bytes, or the whole file
        {
            uint binLength = BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan((int)next));
            uint binType = BinaryPrimitives.ReadUInt32LittleEndian(head.AsSpan((int)next + 4));
            if (binType == BinChunk && next + 8 + binLength > declared)
                throw new MeshImportException(path, null, $"truncated .glb: the BIN chunk declares {binLength} bytes but only {declared - next - 8} follow");
        }
        return head.AsMemory(20, (int)jsonLength);
    }

    /// <summary>Parses the JSON and checks every external buffer and image it names.</summary>
    public static void CheckReferences(ReadOnlyMemory<byte> json, string path, bool isGlb)
    {
        long bad = Files.Utf8Text.FirstInvalidByte(json.Span);
        if (bad >= 0)
            throw new MeshImportException(path, null, $"byte {bad} of the JSON{(isGlb ? " chunk" : "")} is not valid UTF-8 (glTF JSON must be UTF-8)");
        JsonDocument doc;
        try
        {
            doc = JsonDocument.Parse(json, new JsonDocumentOptions { MaxDepth = 256 });
        }
        catch (JsonException e)
        {
            string where = e.LineNumber is { } l ? $" at line {l + 1}, column {(e.BytePositionInLine ?? 0) + 1}" : "";
            throw new MeshImportException(path, null, $"malformed JSON{(isGlb ? " in the JSON chunk" : "")}{where}: {QuotedText.Without(FirstSentence(e.Message))}", e);
        }
        using (doc)
        {
            if (doc.RootElement.ValueKind != JsonValueKind.Object)
                throw new MeshImportException(path, null, "the glTF JSON must be an object");
            string directory = Path.GetDirectoryName(Path.GetFullPath(path)) ?? ".";
            if (doc.RootElement.TryGetProperty("buffers", out JsonElement buffers) && buffers.ValueKind == JsonValueKind.Array)
            {
                int i = 0;
                foreach (JsonElement b in buffers.EnumerateArray())
                    CheckExternal(b, "buffer", i++, directory, path, requiredLength: ByteLength(b));
            }
            if (doc.RootElement.TryGetProperty("images", out JsonElement images) && images.ValueKind == JsonValueKind.Array)
            {
                int i = 0;
                foreach (JsonElement im in images.EnumerateArray())
                    CheckExternal(im, "image", i++, directory, path, requiredLength: 1);
            }
        }
    }

    private static long ByteLength(JsonElement buffer) =>
        buffer.ValueKind == JsonValueKind.Object && buffer.TryGetProperty("byteLength", out JsonElement n) && n.TryGetInt64(out long v) ? v : 0;

    private static void CheckExternal(JsonElement element, string kind, int index, string directory, string path, long requiredLength)
    {
        if (element.ValueKind != JsonValueKind.Object || !element.TryGetProperty("uri", out JsonElement uriElement) ||
            uriElement.ValueKind != JsonValueKind.String) return;
        string uri = uriElement.GetString()!;
        if (uri.StartsWith("data:", StringComparison.OrdinalIgnoreCase)) return;
        string resolved = Resolve(directory, uri) ?? throw new MeshImportException(path, null, $"{kind} {index} has an unusable uri '{uri}'");
        if (Files.ReferencePolicy.Violation(resolved, uri) is { } outside)
            throw new MeshImportException(path, null, $"{kind} {index}: {outside}");
        if (!File.Exists(resolved))
            throw new MeshImportException(path, null, $"{kind} {index} '{uri}' is missing (looked for '{resolved}')");
        try { Files.InputFile.Check(resolved, kind == "image" ? Files.InputLimits.ImageFileBytes : Files.InputLimits.MeshFileBytes, $"glTF {kind}"); }
        catch (IOException e) { throw new MeshImportException(path, null, $"{kind} {index}: {e.Message}", e); }
        long length = new FileInfo(resolved).Length;
        if (length < requiredLength)
            throw new MeshImportException(path, null,
                $"{kind} {index} '{uri}' has {length} bytes but the file declares byteLength {requiredLength} (truncated?)");
    }

    /// <summary>The full path a relative (percent-encoded) uri names beside the glTF file, or null when it names no usable path.</summary>
    internal static string? Resolve(string directory, string uri)
    {
        string relative;
        try { relative = Uri.UnescapeDataString(uri); }
        catch (UriFormatException) { relative = uri; }
        try { return Path.GetFullPath(Path.Combine(directory, relative)); }
        catch (Exception e) when (e is ArgumentException or NotSupportedException or PathTooLongException) { return null; }
    }

    private static string FirstSentence(string message)
    {
        int cut = message.IndexOf(" Path:", StringComparison.Ordinal);
        return (cut > 0 ? message[..cut] : message).TrimEnd();
    }
}
