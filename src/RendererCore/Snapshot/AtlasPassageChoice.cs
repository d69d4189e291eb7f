using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry.Primitives;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>
/// Which ball passage a scene whose atlas leaves <see cref="AtlasDesc.Passage"/> unset runs: the tabled one
/// (<c>Relativity.Wormholes.ThroatDeflection</c>, a look-up per ball visit) when that loses nothing the integrated one would render,
/// that is when no object of any universe reaches into a mouth's ball (the tabled passage tests no geometry inside a
/// ball), and the integrated one otherwise. The table's own accuracy is built in: it is refined until every check ray is
/// within its tolerance (1e-7 rad) of the integrated passage.
/// </summary>
public static class AtlasPassageChoice
{
    /// <summary>The passage <paramref name="scene"/>'s atlas runs, and why (a phrase for the effective config).</summary>
    /// <exception cref="ArgumentException">The scene has no atlas.</exception>
    public static (AtlasPassage Passage, string Reason) Choose(SceneDescription scene)
    {
        AtlasDesc atlas = scene.Atlas ?? throw new ArgumentException("the scene has no atlas", nameof(scene));
        if (atlas.Passage is { } set) return (set, "set");
        if (atlas.Compositing == AtlasCompositing.Film) return (AtlasPassage.Tabled, "film compositing");
        return ObjectInMouth(scene) is { } where
            ? (AtlasPassage.Integrated, $"auto: {where} reaches into a mouth's ball")
            : (AtlasPassage.Tabled, "auto: no object reaches into a mouth's ball");
    }

    /// <summary>The path of an object of some universe that reaches into a mouth's ball there, or null.</summary>
    public static string? ObjectInMouth(SceneDescription scene)
    {
        AtlasDesc atlas = scene.Atlas ?? throw new ArgumentException("the scene has no atlas", nameof(scene));
        foreach (WormholeDesc w in atlas.Wormholes)
        {
            // The compact flare is exactly flat beyond r = ρ + w/2 (CompactFlareProfile.MouthRadius), the ball's chart radius.
            double radius = w.Rho + 0.5 * w.FlareWidth;
            foreach (MouthDesc mouth in (ReadOnlySpan<MouthDesc>)[w.A, w.B])
            {
                if (mouth.Universe < 0 || mouth.Universe > atlas.Universes.Count) continue;
                SceneDescription universe = mouth.Universe == 0 ? scene : atlas.Universes[mouth.Universe - 1];
                if (Reaching(universe, mouth.Placement.T, radius * mouth.Scale) is { } path) return path;
            }
        }
        return null;
    }

    /// <summary>The first object of <paramref name="scene"/> whose bounds come within <paramref name="radius"/> of <paramref name="centre"/>.</summary>
    private static string? Reaching(SceneDescription scene, Double3 centre, double radius)
    {
        foreach (PrimitiveDesc p in scene.Primitives)
        {
            if (p.Kind == PrimitiveKind.Plane)
            {
                // The infinite plane y = 0 of its frame: its distance from the centre, exactly.
                Double3 normal = Double3.Cross(p.WorldFromLocal.TransformVector(Double3.UnitZ), p.WorldFromLocal.TransformVector(Double3.UnitX)).Normalized();
                if (Math.Abs(Double3.Dot(centre - p.WorldFromLocal.T, normal)) < radius) return p.Path;
                continue;
            }
            if (Near(LocalPrimitive.WorldBounds(p.Kind, p.WorldFromLocal), centre, radius)) return p.Path;
        }
        foreach (MeshInstanceDesc m in scene.MeshInstances)
        {
            Aabb3 local = Aabb3.Empty;
            var mesh = scene.Meshes[m.MeshIndex].Mesh;
            for (int v = 0; v < mesh.VertexCount; v++)
                if (mesh.GetVertex(v) is { } q && q.IsFinite()) local = local.Include(q);
            if (!local.IsEmpty && Near(m.WorldFromLocal.TransformBox(local), centre, radius)) return m.Path;
        }
        return null;
    }

    /// <summary>Whether the box comes within <paramref name="radius"/> of <paramref name="centre"/> (its nearest point; conservative for what it bounds).</summary>
    private static bool Near(Aabb3 box, Double3 centre, double radius)
    {
        if (box.IsEmpty) return false;
        var nearest = new Double3(Math.Clamp(centre.X, box.Min.X, box.Max.X), Math.Clamp(centre.Y, box.Min.Y, box.Max.Y), Math.Clamp(centre.Z, box.Min.Z, box.Max.Z));
        return !((nearest - centre).LengthSquared() >= radius * radius);
    }
}
