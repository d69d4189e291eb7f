using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;

namespace XPrimeRay.SceneHost.Tests.Meshes;

/// <summary>
/// Writes small glTF files that exercise the fast reader's cases: a 3 × 3 grid of vertices (no two triangles degenerate),
/// its indices in a chosen component type and mode, optionally interleaved with normals and UVs (a strided buffer view),
/// a TRS parent node and a matrix child that both hold the mesh, and a material with factors; as a .glb with a BIN chunk
/// or as a .gltf with a base64 data URI.
/// </summary>
internal static class TestGltf
{
    /// <param name="indexType">5121, 5123 or 5125; 0 for a primitive without indices.</param>
    /// <param name="mode">4 (triangles), 5 (strip) or 6 (fan).</param>
    /// <param name="badIndex">When ≥ 0, the index at this position becomes 40 (out of range).</param>
    public static string Write(string dir, int indexType, int mode, bool interleaved, bool dataUri, int badIndex = -1)
    {
        int[] indices = mode switch { 4 => [0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4], 5 => [0, 3, 1, 4, 2, 5], _ => [4, 0, 1, 2, 5] };
        if (badIndex >= 0) indices[badIndex] = 40;
        var bin = new List<byte>();
        void F(float f) => bin.AddRange(BitConverter.GetBytes(f));
        for (int v = 0; v < 9; v++)
        {
            int i = v % 3, j = v / 3;
            F(i); F(j); F(0.1f * i * i * (j + 1)); // never three on a line, even in file order
            if (!interleaved) continue;
            F(0); F(0.6f); F(0.8f);
            F(0.5f * i); F(1 - 0.5f * j);
        }
        int vertexBytes = bin.Count, stride = interleaved ? 32 : 12;
        int size = indexType switch { 5121 => 1, 5123 => 2, _ => 4 };
        if (indexType != 0)
            foreach (int x in indices)
                bin.AddRange(size == 1 ? [(byte)x] : size == 2 ? BitConverter.GetBytes((ushort)x) : BitConverter.GetBytes(x));
        int indexBytes = bin.Count - vertexBytes;
        while (bin.Count % 4 != 0) bin.Add(0);

        var accessors = new List<string> { "{\"bufferView\":0,\"byteOffset\":0,\"componentType\":5126,\"count\":9,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[2,2,1.2]}" };
        string attributes = "\"POSITION\":0";
        if (interleaved)
        {
            accessors.Add("{\"bufferView\":0,\"byteOffset\":12,\"componentType\":5126,\"count\":9,\"type\":\"VEC3\"}");
            accessors.Add("{\"bufferView\":0,\"byteOffset\":24,\"componentType\":5126,\"count\":9,\"type\":\"VEC2\"}");
            attributes += ",\"NORMAL\":1,\"TEXCOORD_0\":2";
        }
        var views = new List<string>
        {
            $"{{\"buffer\":0,\"byteLength\":{vertexBytes},\"byteOffset\":0{(interleaved ? $",\"byteStride\":{stride}" : "")},\"target\":34962}}",
        };
        string indicesRef = "";
        if (indexType != 0)
        {
            views.Add($"{{\"buffer\":0,\"byteLength\":{indexBytes},\"byteOffset\":{vertexBytes},\"target\":34963}}");
            accessors.Add($"{{\"bufferView\":1,\"componentType\":{indexType},\"count\":{indices.Length},\"type\":\"SCALAR\"}}");
            indicesRef = $",\"indices\":{accessors.Count - 1}";
        }
        string buffer = dataUri
            ? $"{{\"byteLength\":{bin.Count},\"uri\":\"data:application/octet-stream;base64,{Convert.ToBase64String(bin.ToArray())}\"}}"
            : $"{{\"byteLength\":{bin.Count}}}";
        string json =
            $"{{\"asset\":{{\"version\":\"2.0\"}},\"scene\":0,\"scenes\":[{{\"nodes\":[0]}}]," +
            "\"nodes\":[{\"name\":\"parent\",\"mesh\":0,\"translation\":[1,2,3],\"rotation\":[0,0.38268343,0,0.92387953],\"scale\":[2,2,0.5],\"children\":[1]}," +
            "{\"name\":\"child\",\"mesh\":0,\"matrix\":[0,1,0,0,-1,0,0,0,0,0,1,0,0.25,-3,7,1]}]," +
            $"\"meshes\":[{{\"name\":\"generated\",\"primitives\":[{{\"attributes\":{{{attributes}}}{indicesRef},\"mode\":{mode},\"material\":0}}]}}]," +
            "\"materials\":[{\"name\":\"paint\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.8,0.3,0.1,0.9]},\"emissiveFactor\":[0.1,0.2,0.3]}]," +
            $"\"accessors\":[{string.Join(",", accessors)}],\"bufferViews\":[{string.Join(",", views)}],\"buffers\":[{buffer}]}}";
        string path = Path.Combine(dir, dataUri ? "generated.gltf" : "generated.glb");
        if (dataUri) { File.WriteAllText(path, json); return path; }
        byte[] jsonBytes = Encoding.UTF8.GetBytes(json);
        int jsonChunk = (jsonBytes.Length + 3) & ~3;
        using var w = new BinaryWriter(File.Create(path));
        w.Write(0x46546C67u); w.Write(2u); w.Write((uint)(12 + 8 + jsonChunk + 8 + bin.Count)); // "glTF", version, length
        w.Write((uint)jsonChunk); w.Write(0x4E4F534Au); w.Write(jsonBytes);                    // "JSON", space-padded
        w.Write(Enumerable.Repeat((byte)' ', jsonChunk - jsonBytes.Length).ToArray());
        w.Write((uint)bin.Count); w.Write(0x004E4942u); w.Write(bin.ToArray());                // "BIN\0"
        return path;
    }
}
