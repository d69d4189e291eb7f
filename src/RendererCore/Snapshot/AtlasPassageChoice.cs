using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry.Primitives;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>
/// Which ball passage a scene whose atlas leaves <see cref="AtlasDesc.Passage"/> unset runs: the tabled one
/// (<c>Relativity.Wormholes.ThroatDeflection</c>, a look-up per ball visit) wherever it renders what the integrated one
/// would: when no object of any universe reaches into a mouth's ball, or when curved-hit refinement is on (the render's
/// SoftGate settings), which re-integrates the tabled path in the balls objects reach into (<see cref="OccupiedMouths"/>)
/// wherever its bound touches a surface; the integrated one otherwise. The table's own accuracy is built in: it is
/// refined until every check ray is within its tolerance (1e-6 rad) of the integrated passage.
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
        if (ObjectInMouth(scene) is not { } where) return (AtlasPassage.Tabled, "auto: no object reaches into a mouth's ball");
        RenderSettingsDesc r = scene.Render;
        return r.RefineRelativeTolerance > 0 && r.RefinePixelBudget > 0 && r.RefineFrameBudgetPerPixel > 0
            ? (AtlasPassage.Tabled, $"auto: {where} reaches into a mouth's ball, whose tabled path is re-integrated where it can touch a surface")
            : (AtlasPassage.Integrated, $"auto: {where} reaches into a mouth's ball and curved-hit refinement is off");
    }

    /// <summary>The path of an object of some universe that reaches into a mouth's ball there, or null.</summary>
    public static string? ObjectInMouth(SceneDescription scene)
    {
        string?[] reaching = Reaching(scene);
        return Array.Find(reaching, path => path is not null);
    }

    /// <summary>
    /// Per mouth (index 2·wormhole for mouth A, + 1 for B): whether an object of its universe reaches into its ball, so
    /// that the tabled passage hands on its path there for refinement.
    /// </summary>
    public static bool[] OccupiedMouths(SceneDescription scene) => Array.ConvertAll(Reaching(scene), path => path is not null);

    /// <summary>Per mouth, the path of the first object that reaches into its ball (null where none does).</summary>
    private static string?[] Reaching(SceneDescription scene)
    {
        AtlasDesc atlas = scene.Atlas ?? throw new ArgumentException("the scene has no atlas", nameof(scene));
        string?[] reaching = new string?[2 * atlas.Wormholes.Count];
        for (int w = 0; w < atlas.Wormholes.Count; w++)
        {
            WormholeDesc wormhole = atlas.Wormholes[w];
            // The compact flare is exactly flat beyond r = ρ + w/2 (CompactFlareProfile.MouthRadius), the ball's chart radius.
            double radius = wormhole.Rho + 0.5 * wormhole.FlareWidth;
            for (int m = 0; m < 2; m++)
            {
                MouthDesc mouth = m == 0 ? wormhole.A : wormhole.B;
                if (mouth.Universe < 0 || mouth.Universe > atlas.Universes.Count) continue;
                SceneDescription universe = mouth.Universe == 0 ? scene : atlas.Universes[mouth.Universe - 1];
                reaching[2 * w + m] = Reaching(universe, mouth.Placement.T, radius * mouth.Scale);
            }
        }
        return reaching;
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
