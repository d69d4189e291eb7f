using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Geometry.Primitives;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>
/// Turns a host-independent <see cref="SceneDescription"/> into an immutable <see cref="SceneSnapshot"/>:
/// the one builder behind every front door (scene files, the Godot tree).
/// </summary>
public static class SnapshotBuilder
{
    /// <summary>
    /// Builds every stage in order on the calling thread. With <paramref name="stats"/>, stages are timed under the
    /// same names as the Core task graph (snapshot, blas, curvatureGrid), so backends' stage times compare.
    /// <paramref name="maxThreads"/> bounds the threads of the BLAS builds (the render's thread count; −1: every core).
    /// </summary>
    public static SceneSnapshot Build(SceneDescription scene, Telemetry.RenderStats? stats = null, int maxThreads = -1)
    {
        SnapshotStages stages;
        using (Scope(stats, "snapshot")) stages = Entities(scene, maxThreads);
        stages.BuildFieldTlas();
        stages.BuildGeometryTlas();
        using (Scope(stats, "blas")) for (int m = 0; m < stages.MeshCount; m++) stages.BuildBlas(m);
        using (Scope(stats, "curvatureGrid")) stages.BuildCurvatureGrid();
        stages.BuildFieldGrid();
        return stages.Assemble();
    }

    private static IDisposable? Scope(Telemetry.RenderStats? stats, string stage) => stats is null ? null : new Telemetry.PerfScope(stats, stage);

    /// <summary>
    /// The first stage: entity SOAs, parameters, materials, in ordinal path order. The acceleration
    /// structures are separate stages (<see cref="SnapshotStages"/>) so a task graph can build them in parallel;
    /// <paramref name="maxThreads"/> bounds the threads each BLAS build uses (−1: every core).
    /// </summary>
    public static SnapshotStages Entities(SceneDescription scene, int maxThreads = -1)
    {
        if (maxThreads == 0 || maxThreads < -1) throw new ArgumentOutOfRangeException(nameof(maxThreads), maxThreads, "a thread count is −1 (every core) or at least 1");
        HashSet<string> interiorPaths = InteriorFieldPaths(scene);
        var fieldOrder = scene.Fields.Where(f => !interiorPaths.Contains(f.Path)).OrderBy(f => f.Path, StringComparer.Ordinal).ToArray();
        Aabb3[] meshBounds = scene.Meshes.Select(m => MeshLocalBounds(m.Mesh)).ToArray();
        var shapes = scene.Primitives.Select(p => new PlacedShape(p.Path, p.Kind, -1, p.WorldFromLocal, p.MaterialIndex, p.InnerRadius))
            .Concat(scene.MeshInstances.Select(m => new PlacedShape(m.Path, PrimitiveKind.Mesh, m.MeshIndex, m.WorldFromLocal, m.MaterialIndex, 0)))
            .OrderBy(p => p.Path, StringComparer.Ordinal).ToArray();
        var (fields, parameters) = BuildFields(fieldOrder);
        var instances = BuildInstances(shapes, scene.Materials.Count, scene.Meshes.Count);
        var geometry = new GeometryEntitySOA
        {
            Paths = shapes.Select(p => p.Path).ToArray(),
            WorldBounds = Enumerable.Range(0, instances.Count).Select(i => WorldBounds(instances, i, meshBounds)).ToArray(),
            InstanceIndex = Enumerable.Range(0, instances.Count).ToArray(),
        };
        CheckMaterials(scene, shapes.Select(p => p.Path).ToArray(), instances.MaterialIndex, geometry.WorldBounds, fields);
        CheckPointLights(scene);
        Aabb3 region = Aabb3.Empty;
        for (int i = 0; i < fields.Count; i++)
            if ((fields.Flags[i] & FieldFlags.Disabled) == 0) region = Aabb3.Union(region, fields.WorldBounds[i]);
        double scale = SceneScale(geometry.WorldBounds, region, scene.Camera.WorldFromCamera.T);
        var interiors = scene.Fields.Where(f => interiorPaths.Contains(f.Path)).OrderBy(f => f.Path, StringComparer.Ordinal)
            .Select(f => BuildFields([f]) is var (soa, p) ? new InteriorFieldSet(f.Path, soa, p) : null!).ToArray();
        return new SnapshotStages(scene, fields, parameters, instances, geometry, BuildMaterials(scene.Materials), region, scale, maxThreads)
        {
            Interiors = interiors,
        };
    }

    /// <summary>
    /// The fields bound to dielectrics' interiors, checked: each names a field of the scene, a GRIN one (an interior
    /// medium is at rest in the object; the Gordon model's moving media are not).
    /// </summary>
    private static HashSet<string> InteriorFieldPaths(SceneDescription scene)
    {
        var paths = new HashSet<string>(StringComparer.Ordinal);
        foreach (MaterialDesc m in scene.Materials)
        {
            if (m.InteriorField is not { } path) continue;
            if (m.Kind != MaterialKind.Dielectric)
                throw new SnapshotBuildException(path, $"material '{m.Name}' binds a field to its interior but is a {m.Kind.ToString().ToLowerInvariant()}; "
                    + "only a dielectric has an interior that light enters: make it a dielectric or drop the interior field.");
            FieldSourceDesc? f = scene.Fields.FirstOrDefault(f => f.Path == path);
            if (f is null)
                throw new SnapshotBuildException(path, $"material '{m.Name}' binds field '{path}' to its interior, but the scene has no such field; "
                    + $"fields: {(scene.Fields.Count == 0 ? "none" : string.Join(", ", scene.Fields.Select(x => x.Path)))}.");
            if (f.Model != MetricModel.GRIN)
                throw new SnapshotBuildException(path, $"field '{path}' fills dielectric material '{m.Name}' but has model {f.Model}; an interior field is a "
                    + "GRIN medium at rest in the object: give it \"model\": \"GRIN\".");
            paths.Add(path);
        }
        return paths;
    }

    /// <summary>A primitive or a mesh instance, before both go into the instance arrays in path order.</summary>
    private readonly record struct PlacedShape(string Path, PrimitiveKind Kind, int MeshId, Affine3 WorldFromLocal, int MaterialIndex, double ShapeParam);

    /// <summary>Box of the mesh's finite vertices (a superset of its valid triangles' box, known before the BLAS is built).</summary>
    private static Aabb3 MeshLocalBounds(Accel.Mesh.TriangleMesh mesh)
    {
        Aabb3 box = Aabb3.Empty;
        for (int v = 0; v < mesh.VertexCount; v++)
        {
            Double3 p = mesh.GetVertex(v);
            if (p.IsFinite()) box = box.Include(p);
        }
        return box;
    }

    private static double SceneScale(Aabb3[] boxes, Aabb3 fieldRegion, Double3 camera)
    {
        Aabb3 all = fieldRegion.IsEmpty ? Aabb3.Empty : fieldRegion;
        all = all.Include(camera);
        foreach (Aabb3 b in boxes)
            if (b.Min.IsFinite() && b.Max.IsFinite()) all = Aabb3.Union(all, b);
        double d = all.Extent.Length();
        return double.IsFinite(d) && d > 1 ? d : 1;
    }

    private static (FieldEntitySOA, PackedParamBuffer) BuildFields(FieldSourceDesc[] src)
    {
        int n = src.Length;
        float[] data = new float[n * PackedParamBuffer.BlockSize];
        var expressions = new List<CompiledIndexExpression>();
        int[] exprIndex = new int[n];
        var worldFromLocal = new Affine3[n];
        var localFromWorld = new Affine3[n];
        var bounds = new Aabb3[n];
        for (int i = 0; i < n; i++)
        {
            FieldSourceDesc f = src[i];
            Validate(f);
            int o = i * PackedParamBuffer.BlockSize;
            data[o + PackedParamBuffer.RInner] = (float)f.RInner;
            data[o + PackedParamBuffer.ROuter] = (float)f.ROuter;
            data[o + PackedParamBuffer.Amplitude] = (float)f.Amplitude;
            data[o + PackedParamBuffer.A] = (float)f.A;
            data[o + PackedParamBuffer.B] = (float)f.B;
            data[o + PackedParamBuffer.C] = (float)f.C;
            data[o + PackedParamBuffer.ProfileRadius] = (float)f.ProfileRadius;
            exprIndex[i] = -1;
            if (f.Curve == FieldCurveType.Expression)
            {
                try { expressions.Add(CompiledIndexExpression.Compile(f.Expression!)); }
                catch (Exception e) { throw new SnapshotBuildException(f.Path, $"expression \"{f.Expression}\" does not compile: {e.Message}"); }
                exprIndex[i] = expressions.Count - 1;
            }
            worldFromLocal[i] = f.WorldFromLocal;
            try { localFromWorld[i] = f.WorldFromLocal.Inverse(); }
            catch (InvalidOperationException) { throw new SnapshotBuildException(f.Path, "transform is singular (zero scale?); give every axis a non-zero scale."); }
            double r = (float)f.ROuter;
            bounds[i] = f.WorldFromLocal.TransformBox(new Aabb3(new Double3(-r, -r, -r), new Double3(r, r, r)));
        }
        var soa = new FieldEntitySOA
        {
            Paths = src.Select(f => f.Path).ToArray(),
            Model = src.Select(f => f.Model).ToArray(),
            Shape = src.Select(f => f.Shape).ToArray(),
            Curve = src.Select(f => f.Curve).ToArray(),
            Flags = src.Select(f => f.Flags).ToArray(),
            WorldFromLocal = worldFromLocal,
            LocalFromWorld = localFromWorld,
            WorldBounds = bounds,
            ParamOffset = Enumerable.Range(0, n).Select(i => i * PackedParamBuffer.BlockSize).ToArray(),
            ExpressionIndex = exprIndex,
            Expressions = expressions.ToArray(),
        };
        return (soa, new PackedParamBuffer(data));
    }

    private static void Validate(FieldSourceDesc f)
    {
        if (!(f.ROuter > 0) || !double.IsFinite(f.ROuter)) throw new SnapshotBuildException(f.Path, $"rOuter must be a positive finite number (got {f.ROuter}).");
        if (!(f.RInner >= 0) || !(f.RInner < f.ROuter)) throw new SnapshotBuildException(f.Path, $"rInner must satisfy 0 ≤ rInner < rOuter (got rInner={f.RInner}, rOuter={f.ROuter}).");
        if (f.Curve == FieldCurveType.Expression && string.IsNullOrWhiteSpace(f.Expression))
            throw new SnapshotBuildException(f.Path, "curve is Expression but no formula \"n\" is given.");
        foreach (double v in new[] { f.A, f.B, f.C, f.Amplitude, f.ProfileRadius })
            if (!double.IsFinite(v)) throw new SnapshotBuildException(f.Path, "field parameters must be finite numbers.");
        if (FieldCurves.UnboundedReason(f.Curve, f.A, f.B, f.C, f.Amplitude) is { } unbounded) throw new SnapshotBuildException(f.Path, unbounded + ".");
    }

    private static InstanceSOA BuildInstances(PlacedShape[] src, int materialCount, int meshCount)
    {
        var localFromWorld = new Affine3[src.Length];
        for (int i = 0; i < src.Length; i++)
        {
            if (src[i].MaterialIndex < 0 || src[i].MaterialIndex >= materialCount)
                throw new SnapshotBuildException(src[i].Path, $"material index {src[i].MaterialIndex} is out of range (0..{materialCount - 1}).");
            if (src[i].Kind == PrimitiveKind.Mesh && (src[i].MeshId < 0 || src[i].MeshId >= meshCount))
                throw new SnapshotBuildException(src[i].Path, $"mesh index {src[i].MeshId} is out of range (0..{meshCount - 1}).");
            try { localFromWorld[i] = src[i].WorldFromLocal.Inverse(); }
            catch (InvalidOperationException) { throw new SnapshotBuildException(src[i].Path, "transform is singular (zero size?); give the object a non-zero size."); }
        }
        return new InstanceSOA
        {
            Kind = src.Select(p => p.Kind).ToArray(),
            MeshId = src.Select(p => p.MeshId).ToArray(),
            MaterialIndex = src.Select(p => p.MaterialIndex).ToArray(),
            WorldFromLocal = src.Select(p => p.WorldFromLocal).ToArray(),
            LocalFromWorld = localFromWorld,
            ShapeParam = src.Select(p => p.ShapeParam).ToArray(),
        };
    }

    private static Aabb3 WorldBounds(InstanceSOA instances, int i, Aabb3[] meshBounds)
    {
        Aabb3 box;
        if (instances.Kind[i] == PrimitiveKind.Mesh)
        {
            Aabb3 local = meshBounds[instances.MeshId[i]];
            // A mesh without a finite vertex can never be hit; a point box keeps the TLAS free of empty boxes.
            box = local.IsEmpty ? new Aabb3(instances.WorldFromLocal[i].T, instances.WorldFromLocal[i].T) : instances.WorldFromLocal[i].TransformBox(local);
        }
        else box = LocalPrimitive.WorldBounds(instances.Kind[i], instances.WorldFromLocal[i]);
        if (!box.Min.IsFinite() || !box.Max.IsFinite()) return box;
        // Pad flat shapes (disk, planar meshes) so zero-thickness boxes still overlap segments that cross them; mesh
        // boxes also by their distance from the origin, so the box transform's rounding cannot cull a hit that the
        // exact triangle test accepts.
        double pad = 1 + box.Extent.MaxComponent();
        if (instances.Kind[i] == PrimitiveKind.Mesh) pad += Math.Max(box.Min.MaxAbsComponent(), box.Max.MaxAbsComponent());
        return box.Expanded(1e-9 * pad);
    }

    /// <summary>
    /// Mirrors and dielectrics spawn rays from their surfaces, which only the Tier-0 GRIN transport starts anywhere (a
    /// metric's rays start from the camera's observer, the analytic bend and the Gordon bridge bend relative to the
    /// camera ray); no scene field may reach into a dielectric (its interior is homogeneous, or its own bound field).
    /// </summary>
    private static void CheckMaterials(SceneDescription scene, string[] paths, int[] materialIndex, Aabb3[] bounds, FieldEntitySOA fields)
    {
        if (scene.Render.MaxPathDepth is < 1 or > RenderSettingsDesc.MaxPathDepthLimit)
            throw new SnapshotBuildException("render", $"maxPathDepth must be from 1 to {RenderSettingsDesc.MaxPathDepthLimit} (got {scene.Render.MaxPathDepth}).");
        for (int i = 0; i < paths.Length; i++)
        {
            MaterialDesc m = scene.Materials[materialIndex[i]];
            if (m.Kind is not (MaterialKind.Mirror or MaterialKind.Dielectric)) continue;
            string kind = m.Kind == MaterialKind.Mirror ? "mirror" : "dielectric";
            string? why = scene.Metric is not null ? $"the scene has a {scene.Metric.Kind} metric, whose rays start only from the camera's observer"
                : scene.Render.Transport == TransportMode.AnalyticBend ? "the analytic bend transport bends rays relative to the camera only"
                : scene.Render.TransportModel == TransportModel.GordonGeodesic ? "the Gordon transport model launches rays from the camera only"
                : null;
            if (why is not null)
                throw new SnapshotBuildException(paths[i], $"material '{m.Name}' is a {kind}, which spawns rays at the surface, but {why}; "
                    + "make the material diffuse or emissive, or render with the GRIN transport.");
            if (m.Kind != MaterialKind.Dielectric) continue;
            if (!(m.Ior > 0) || !double.IsFinite(m.Ior))
                throw new SnapshotBuildException(paths[i], $"material '{m.Name}': ior must be a positive finite number (got {m.Ior}).");
            for (int f = 0; f < fields.Count; f++)
                if ((fields.Flags[f] & FieldFlags.Disabled) == 0 && fields.WorldBounds[f].Overlaps(bounds[i]))
                    throw new SnapshotBuildException(paths[i], $"dielectric material '{m.Name}' overlaps field '{fields.Paths[f]}': a dielectric's "
                        + "interior is its own medium (index ior, or the field its \"interior\" names), so no scene field may reach into it; move the object "
                        + "or the field apart, or bind the field to the glass with the material's \"interior\".");
        }
    }

    /// <summary>
    /// Point lights are finite and cast shadows, whose rays only the Tier-0 GRIN transport starts at surfaces: in a metric,
    /// analytic-bend, Gordon or atlas scene they are refused rather than shining through every occluder.
    /// </summary>
    private static void CheckPointLights(SceneDescription scene)
    {
        var points = scene.Light.Points;
        for (int i = 0; i < points.Count; i++)
        {
            PointLightDesc p = points[i];
            if (!p.Position.IsFinite() || !(p.Intensity >= 0) || !double.IsFinite(p.Intensity) || !p.Color.IsFinite())
                throw new SnapshotBuildException($"light/points/{i}", "a point light needs a finite position, a finite colour and an intensity ≥ 0.");
            if (!(p.Range > 0) || !(p.Decay >= 0) || !double.IsFinite(p.Decay))
                throw new SnapshotBuildException($"light/points/{i}", $"a point light needs a range > 0 (or none) and a finite decay ≥ 0, not range {p.Range}, decay {p.Decay}.");
        }
        if (points.Count == 0) return;
        string? why = scene.Metric is not null ? $"the scene has a {scene.Metric.Kind} metric, whose rays start only from the camera's observer"
            : scene.Atlas is not null ? "the scene has an atlas, whose rays start only from the camera"
            : scene.Render.Transport == TransportMode.AnalyticBend ? "the analytic bend transport bends rays relative to the camera only"
            : scene.Render.TransportModel == TransportModel.GordonGeodesic ? "the Gordon transport model launches rays from the camera only"
            : null;
        if (why is not null)
            throw new SnapshotBuildException("light/points", $"the scene has {points.Count} point light(s), whose shadow rays start at surfaces, but {why}; "
                + "light it with the directional light (light.direction) instead, or render with the GRIN transport.");
    }

    private static MaterialTable BuildMaterials(IReadOnlyList<MaterialDesc> src) => new()
    {
        Names = src.Select(m => m.Name).ToArray(),
        BaseColor = src.Select(m => m.BaseColor).ToArray(),
        Kind = src.Select(m => m.Kind).ToArray(),
        Ior = src.Select(m => m.Kind == MaterialKind.Dielectric ? m.Ior : 1).ToArray(),
        InteriorField = src.Select(m => m.Kind == MaterialKind.Dielectric ? m.InteriorField : null).ToArray(),
        Emission = src.Select(m => m.Emission).ToArray(),
        HasChecker = src.Select(m => m.CheckerColor.HasValue).ToArray(),
        CheckerColor = src.Select(m => m.CheckerColor ?? m.BaseColor).ToArray(),
        CheckerScale = src.Select(m => m.CheckerScale).ToArray(),
        BaseColorTexture = src.Select(m => m.BaseColorTexture).ToArray(),
        EmissiveTexture = src.Select(m => m.EmissiveTexture).ToArray(),
    };
}
