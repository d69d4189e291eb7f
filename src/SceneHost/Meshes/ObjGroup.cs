using System.Collections.Generic;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>The faces of one OBJ (object or group, material) run, with its own vertices: one per distinct (v, vt, vn) corner.</summary>
internal sealed class ObjGroup
{
    // The first corner seen with each position (its vertex index + 1; 0: none yet) answers most lookups without
    // hashing, since exporters mostly give each position one uv and one normal; other corners go through the dictionary.
    private int[] _firstByPosition = [];
    private readonly Dictionary<(int, int, int), int> _vertexOf = [];
    private readonly List<(int V, int Vt, int Vn)> _vertices = [];
    private readonly List<int> _indices = [];
    private int _cornersWithUv, _cornersWithNormal, _corners;

    public ObjGroup(string name, int material) { Name = name; Material = material; }

    public string Name { get; }
    public int Material { get; }

    /// <summary>Adds a polygon as a fan from its first corner (exact for the convex polygons exporters write).</summary>
    public void AddPolygon(List<(int V, int Vt, int Vn)> corners)
    {
        int first = Vertex(corners[0]);
        int previous = Vertex(corners[1]);
        for (int k = 2; k < corners.Count; k++)
        {
            int next = Vertex(corners[k]);
            _indices.Add(first); _indices.Add(previous); _indices.Add(next);
            previous = next;
        }
    }

    public ImportedMesh? Build(float[] positions, float[] uvs, float[] normals, ImportStats stats)
    {
        bool withUv = _cornersWithUv == _corners, withNormal = _cornersWithNormal == _corners;
        if (!withUv && _cornersWithUv > 0) stats.PartialUvsDropped++;
        if (!withNormal && _cornersWithNormal > 0) stats.PartialNormalsDropped++;
        int n = _vertices.Count;
        float[] p = new float[3 * n];
        float[]? uv = withUv ? new float[2 * n] : null;
        float[]? nrm = withNormal ? new float[3 * n] : null;
        for (int i = 0; i < n; i++)
        {
            (int v, int vt, int vn) = _vertices[i];
            p[3 * i] = positions[3 * v]; p[3 * i + 1] = positions[3 * v + 1]; p[3 * i + 2] = positions[3 * v + 2];
            if (uv is not null) { uv[2 * i] = uvs[2 * vt]; uv[2 * i + 1] = uvs[2 * vt + 1]; }
            if (nrm is not null) { nrm[3 * i] = normals[3 * vn]; nrm[3 * i + 1] = normals[3 * vn + 1]; nrm[3 * i + 2] = normals[3 * vn + 2]; }
        }
        return MeshAssembler.Assemble(Name, p, _indices, nrm, uv, Material, stats);
    }

    private int Vertex((int V, int Vt, int Vn) corner)
    {
        _corners++;
        if (corner.Vt >= 0) _cornersWithUv++;
        if (corner.Vn >= 0) _cornersWithNormal++;
        if (corner.V < _firstByPosition.Length && _firstByPosition[corner.V] is > 0 and int first && _vertices[first - 1] == corner)
            return first - 1;
        if (_vertexOf.TryGetValue(corner, out int index)) return index;
        index = _vertices.Count;
        _vertices.Add(corner);
        if (corner.V >= _firstByPosition.Length) System.Array.Resize(ref _firstByPosition, System.Math.Max(corner.V + 1, 2 * _firstByPosition.Length));
        if (_firstByPosition[corner.V] == 0) _firstByPosition[corner.V] = index + 1;
        else _vertexOf[corner] = index;
        return index;
    }
}
