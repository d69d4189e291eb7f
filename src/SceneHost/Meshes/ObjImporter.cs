using System;
using System.Collections.Generic;
using System.IO;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// Wavefront OBJ reader: <c>v</c>, <c>vt</c>, <c>vn</c>, <c>f</c> (any polygon, fan-triangulated; corners
/// <c>v</c>, <c>v/vt</c>, <c>v//vn</c>, <c>v/vt/vn</c>; negative indices count back from the last element
/// defined so far), <c>o</c>/<c>g</c> (start a new mesh), <c>usemtl</c>, <c>mtllib</c>. One mesh per
/// (object or group, material); each gets an identity instance. Vertex colours after <c>v x y z</c> are ignored.
/// </summary>
internal static class ObjImporter
{
    public static ImportedScene Import(string path)
    {
        byte[] text = LineFormat.ReadCheckedBytes(path, "OBJ file");
        string directory = Path.GetDirectoryName(Path.GetFullPath(path)) ?? ".";
        // Referenced files are named relative to the same folder as the caller's path, so messages read alike.
        string shownDirectory = Path.GetDirectoryName(path) ?? "";
        var stats = new ImportStats();
        var textures = new TextureFiles();
        var materials = new List<ImportedMaterial>();
        var materialByName = new Dictionary<string, int>(StringComparer.Ordinal);
        var positions = new List<float>();
        var uvs = new List<float>();
        var normals = new List<float>();
        var groups = new List<ObjGroup>();
        var groupByKey = new Dictionary<(string, int), ObjGroup>();
        string name = Path.GetFileNameWithoutExtension(path);
        int material = -1;
        ObjGroup? current = null;
        var corners = new List<(int V, int Vt, int Vn)>();

        // Spans into a reused decoding buffer, no allocation per line or token: a 15 MB mesh is mostly v and f lines.
        var cursor = new Utf8LineCursor(text);
        int line = 0;
        while (cursor.Next(out ReadOnlySpan<char> raw))
        {
            line++;
            ReadOnlySpan<char> rest = LineFormat.WithoutComment(raw);
            ReadOnlySpan<char> keyword = LineFormat.NextToken(ref rest);
            if (keyword.IsEmpty) continue;
            switch (keyword)
            {
                case "v":
                    Expect(rest, 3, path, line, "v needs x y z");
                    for (int k = 0; k < 3; k++) positions.Add(LineFormat.Finite(LineFormat.NextToken(ref rest), path, line, "vertex coordinate"));
                    break;
                case "vt":
                    Expect(rest, 1, path, line, "vt needs u [v]");
                    uvs.Add(LineFormat.Finite(LineFormat.NextToken(ref rest), path, line, "texture coordinate"));
                    // OBJ's v grows upwards from the image's bottom row; ours (glTF's) grows downwards from the top.
                    ReadOnlySpan<char> v = LineFormat.NextToken(ref rest);
                    uvs.Add(1 - (v.IsEmpty ? 0 : LineFormat.Finite(v, path, line, "texture coordinate")));
                    break;
                case "vn":
                    Expect(rest, 3, path, line, "vn needs x y z");
                    for (int k = 0; k < 3; k++) normals.Add(LineFormat.Finite(LineFormat.NextToken(ref rest), path, line, "normal component"));
                    break;
                case "f":
                    int count = TokenCount(rest);
                    if (count < 3)
                        throw new MeshImportException(path, line, $"face has {count} corner{(count == 1 ? "" : "s")}; a face needs at least 3");
                    corners.Clear();
                    for (int k = 1; k <= count; k++)
                        corners.Add(Corner(LineFormat.NextToken(ref rest), k, positions.Count / 3, uvs.Count / 2, normals.Count / 3, path, line));
                    current ??= Group(name, material, groups, groupByKey);
                    current.AddPolygon(corners);
                    if (corners.Count > 3) stats.PolygonsTriangulated++;
                    break;
                case "o":
                case "g":
                    string label = rest.Trim().ToString();
                    if (label.Length > 0) name = label;
                    current = null;
                    break;
                case "usemtl":
                    string materialName = rest.Trim().ToString();
                    if (materialByName.TryGetValue(materialName, out int index)) material = index;
                    else { material = -1; stats.UnknownMaterialsDefaulted++; }
                    current = null;
                    break;
                case "mtllib":
                    foreach (string library in Libraries(rest.Trim().ToString(), directory))
                    {
                        if (Files.ReferencePolicy.Violation(Path.Combine(directory, library), library) is { } outside)
                            throw new MeshImportException(path, line, outside);
                        if (!File.Exists(Path.Combine(directory, library)))
                            throw new MeshImportException(path, line,
                                $"material library '{library}' is missing (looked for '{Path.GetFullPath(Path.Combine(directory, library))}')");
                        MtlReader.Read(Path.Combine(shownDirectory, library), materials, materialByName, textures, stats);
                    }
                    break;
                case "l":
                case "p":
                    stats.LinesAndPointsSkipped++;
                    break;
                default:
                    stats.StatementsIgnored++;
                    break;
            }
        }

        float[] positionArray = positions.ToArray(), uvArray = uvs.ToArray(), normalArray = normals.ToArray();
        var meshes = new List<ImportedMesh>();
        var instances = new List<ImportedInstance>();
        foreach (ObjGroup g in groups)
        {
            if (g.Build(positionArray, uvArray, normalArray, stats) is not { } mesh) continue;
            instances.Add(new ImportedInstance(meshes.Count, RendererCore.Common.Affine3.Identity, mesh.Name));
            meshes.Add(mesh);
        }
        // Unknown statements are skipped, so a binary, truncated or non-OBJ file would otherwise import as nothing.
        if (meshes.Count == 0)
            throw new MeshImportException(path, null, string.Create(System.Globalization.CultureInfo.InvariantCulture,
                $"the file has no faces ({positions.Count / 3} vertices, {line} lines, {stats.StatementsIgnored} statements not understood): an empty, truncated or non-OBJ file"));
        return new ImportedScene(path, meshes, materials, instances, stats);
    }

    private static ObjGroup Group(string name, int material, List<ObjGroup> groups, Dictionary<(string, int), ObjGroup> byKey)
    {
        if (byKey.TryGetValue((name, material), out ObjGroup? g)) return g;
        g = new ObjGroup(name, material);
        byKey[(name, material)] = g;
        groups.Add(g);
        return g;
    }

    /// <summary>Checks that at least <paramref name="count"/> tokens follow the keyword, before any is parsed.</summary>
    private static void Expect(ReadOnlySpan<char> rest, int count, string file, int line, string usage)
    {
        if (TokenCount(rest) < count) throw new MeshImportException(file, line, usage);
    }

    private static int TokenCount(ReadOnlySpan<char> rest)
    {
        int n = 0;
        while (!LineFormat.NextToken(ref rest).IsEmpty) n++;
        return n;
    }

    /// <summary>One face corner "v", "v/vt", "v//vn" or "v/vt/vn" as 0-based indices (−1 when absent).</summary>
    private static (int V, int Vt, int Vn) Corner(ReadOnlySpan<char> token, int corner, int vCount, int vtCount, int vnCount, string file, int line)
    {
        int slash1 = token.IndexOf('/');
        ReadOnlySpan<char> vPart = slash1 < 0 ? token : token[..slash1], vtPart = default, vnPart = default;
        int parts = 1;
        if (slash1 >= 0)
        {
            ReadOnlySpan<char> after = token[(slash1 + 1)..];
            int slash2 = after.IndexOf('/');
            vtPart = slash2 < 0 ? after : after[..slash2];
            parts = 2;
            if (slash2 >= 0)
            {
                vnPart = after[(slash2 + 1)..];
                parts = vnPart.Contains('/') ? 4 : 3;
            }
        }
        if (parts > 3 || vPart.IsEmpty)
            throw new MeshImportException(file, line, $"face corner {corner} is not v, v/vt, v//vn or v/vt/vn");
        int v = Index(vPart, corner, vCount, "face index", "vertices", file, line);
        int vt = !vtPart.IsEmpty ? Index(vtPart, corner, vtCount, "texture coordinate index", "texture coordinates", file, line) : -1;
        int vn = !vnPart.IsEmpty ? Index(vnPart, corner, vnCount, "normal index", "normals", file, line) : -1;
        return (v, vt, vn);
    }

    private static int Index(ReadOnlySpan<char> s, int corner, int count, string what, string plural, string file, int line)
    {
        if (!int.TryParse(s, System.Globalization.NumberStyles.AllowLeadingSign, System.Globalization.CultureInfo.InvariantCulture, out int i))
            throw new MeshImportException(file, line, $"{what} of face corner {corner} is not an integer");
        if (i == 0)
            throw new MeshImportException(file, line, $"{what} 0 is invalid (OBJ counts from 1; negative indices count back from the last)");
        int zeroBased = i > 0 ? i - 1 : count + i;
        if (zeroBased < 0 || zeroBased >= count)
            throw new MeshImportException(file, line, $"{what} {i} out of range ({count} {plural} defined so far)");
        return zeroBased;
    }

    /// <summary>The library file names: the whole rest of the line when such a file exists (names with spaces), else its tokens.</summary>
    private static IEnumerable<string> Libraries(string rest, string directory)
    {
        if (rest.Length == 0) return [];
        if (File.Exists(Path.Combine(directory, rest))) return [rest];
        return rest.Split((char[]?)null, StringSplitOptions.RemoveEmptyEntries);
    }
}
