using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// WormholeMouth3D nodes → the scene's <see cref="AtlasDesc"/>. Each mouth is one compact-flare wormhole: its end A is the
/// node itself (its global transform: a rotation, a translation and a uniform scale), its end B sits at FarTransform in the
/// far scene (FarScene, a .tscn read from its file), which becomes a universe of its own. A far scene may not hold mouths.
/// </summary>
public static class GodotWormholeMapping
{
    public const string Kind = "WormholeMouth3D";
    public const string FarScene = "FarScene", FarTransform = "FarTransform", Rho = "Rho", HalfLength = "HalfLength", FlareWidth = "FlareWidth",
        CrossingBudget = "CrossingBudget";

    /// <summary>Every export the mapping reads (what the live reader must ask the node for).</summary>
    public static IReadOnlyList<string> All { get; } = [FarScene, FarTransform, Rho, HalfLength, FlareWidth, CrossingBudget];

    /// <summary>Set while a far scene is read: its own mouths are an error, and are not followed (no loops of files).</summary>
    [ThreadStatic] private static bool _readingFar;

    /// <summary>True while a mouth's far scene is being read (on this thread): its nodes form a universe of an atlas.</summary>
    internal static bool ReadingFarScene => _readingFar;

    /// <summary>The atlas of <paramref name="mouths"/> (null when there are none); problems go to <paramref name="error"/> as (owner, line, problem, fix).</summary>
    public static AtlasDesc? Atlas(IReadOnlyList<(string Owner, GodotNode Node, Affine3 World)> mouths, Action<string> warn,
        Action<string, int, string, string> error)
    {
        if (mouths.Count == 0) return null;
        if (_readingFar)
        {
            foreach (var (owner, node, _) in mouths)
                error(owner, node.Line, "a wormhole's far scene holds a WormholeMouth3D of its own", "put every mouth in the main scene; a far scene holds only its own objects, light and sky");
            return null;
        }
        var universes = new List<SceneDescription>();
        var wormholes = new List<WormholeDesc>();
        int budget = int.MaxValue;
        foreach (var (owner, node, world) in mouths)
        {
            IReadOnlyDictionary<string, object?> p = node.Properties;
            budget = Math.Min(budget, Math.Clamp(GodotValues.Integer(p, CrossingBudget, 16, owner, warn), 0, 1024));
            if (Rigid(world, out Affine3 nearPlacement, out double nearScale) is { } nearProblem)
            {
                error(owner, node.Line, $"the node's global transform {nearProblem}", "scale it uniformly (same factor on every axis), without shear or mirroring");
                continue;
            }
            Affine3 far = p.GetValueOrDefault(FarTransform) as Affine3? ?? Affine3.Identity;
            if (Rigid(far, out Affine3 farPlacement, out double farScale) is { } farProblem)
            {
                error(owner, node.Line, $"{FarTransform} {farProblem}", "give the far mouth a uniform scale, without shear or mirroring");
                continue;
            }
            if (FarSceneOf(p, owner, node.Line, warn, error) is not { } farScene) continue;
            universes.Add(farScene);
            wormholes.Add(new WormholeDesc
            {
                Rho = Positive(p, Rho, 1, owner, warn),
                HalfLength = Math.Max(0, GodotValues.Number(p, HalfLength, 0, owner, warn)),
                FlareWidth = Positive(p, FlareWidth, 1, owner, warn),
                A = new MouthDesc { Universe = 0, Placement = nearPlacement, Scale = nearScale },
                B = new MouthDesc { Universe = universes.Count, Placement = farPlacement, Scale = farScale },
                Path = owner,
            });
        }
        return new AtlasDesc { Universes = universes, Wormholes = wormholes, CrossingBudget = budget == int.MaxValue ? 16 : budget };
    }

    private static double Positive(IReadOnlyDictionary<string, object?> p, string key, double fallback, string owner, Action<string> warn)
    {
        double v = GodotValues.Number(p, key, fallback, owner, warn);
        if (v > 0 && double.IsFinite(v)) return v;
        warn($"{owner}: {key} must be a finite number > 0 (got {v}); using {fallback}");
        return fallback;
    }

    private static SceneDescription? FarSceneOf(IReadOnlyDictionary<string, object?> p, string owner, int line, Action<string> warn,
        Action<string, int, string, string> error)
    {
        if (p.GetValueOrDefault(FarScene) is not GodotResource scene || (scene.ResolvedPath ?? scene.Path) is not { } path)
        {
            error(owner, line, $"{FarScene} is not set: a mouth needs the scene its far side opens onto", $"set {FarScene} to a .tscn (its objects, light and sky form the far universe)");
            return null;
        }
        if (!path.EndsWith(".tscn", StringComparison.OrdinalIgnoreCase))
        {
            error(owner, line, $"{FarScene} '{path}' is not a .tscn text scene", "save the far scene as .tscn");
            return null;
        }
        _readingFar = true;
        try
        {
            SceneDescription far = TscnSceneLoader.Load(path, out IReadOnlyList<string> farWarnings);
            // What the far scene's own mapping skipped or defaulted is reported too, named by the far scene.
            foreach (string w in farWarnings) warn($"{owner}: {FarScene} '{path}': {w}");
            if (far.Metric is not null || far.Fields.Count > 0)
            {
                error(owner, line, $"the far scene '{path}' has a MetricSource3D or FieldSource3D nodes, but the universes of a wormhole scene are flat", "remove them from the far scene");
                return null;
            }
            return far;
        }
        catch (SceneFileException e)
        {
            error(owner, line, $"the far scene '{path}' cannot be read:{Environment.NewLine}{e.Message}", "fix the far scene");
            return null;
        }
        finally { _readingFar = false; }
    }

    /// <summary>Null when <paramref name="m"/> is a rotation, a translation and a uniform scale (returned apart); else what is wrong.</summary>
    private static string? Rigid(Affine3 m, out Affine3 placement, out double scale)
    {
        scale = m.Column(0).Length();
        placement = Affine3.Identity;
        if (!(scale > 0) || !double.IsFinite(scale)) return "has a zero or non-finite scale";
        var unit = Affine3.FromColumns(m.Column(0) / scale, m.Column(1) / scale, m.Column(2) / scale, m.T);
        if (Math.Abs(m.Column(1).Length() / scale - 1) > 1e-6 || Math.Abs(m.Column(2).Length() / scale - 1) > 1e-6 || !MetricPlacement.IsRigid(in unit))
            return "is not a rotation, a translation and one uniform scale";
        placement = unit;
        return null;
    }
}
