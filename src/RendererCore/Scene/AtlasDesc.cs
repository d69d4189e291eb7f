using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// A scene of several universes joined by wormholes (charter §15): universe 0 is the scene itself, universes 1 … N are
/// <see cref="Universes"/>, each a scene of its own (geometry, sky, light). Rays fly straight in each universe and curve
/// only inside mouth balls.
/// </summary>
public sealed record AtlasDesc
{
    /// <summary>Universes 1 … N (universe 0 is the scene holding this atlas); the root scene's camera and render settings apply.</summary>
    public IReadOnlyList<SceneDescription> Universes { get; init; } = [];
    public IReadOnlyList<WormholeDesc> Wormholes { get; init; } = [];
    /// <summary>The universe the camera stands in.</summary>
    public int CameraUniverse { get; init; }
    /// <summary>Most throats one ray may pass; a ray that would pass more ends as <c>TerminationCode.CrossingBudget</c>.</summary>
    public int CrossingBudget { get; init; } = 16;
    /// <summary>World radius about each universe's origin beyond which a ray with no mouth ahead has escaped.</summary>
    public double EscapeRadius { get; init; } = 1e4;
    /// <summary>Integration inside the mouth balls: DOPRI5 at this tolerance.</summary>
    public double Tolerance { get; init; } = 1e-9;

    /// <summary>How light that passes a throat is coloured: followed ray by ray (exact), or from a film of the far side (a preview).</summary>
    public AtlasCompositing Compositing { get; init; } = AtlasCompositing.PerRay;
    /// <summary>
    /// How a ray crosses a mouth's ball; null: chosen from the scene when its config is resolved or its snapshot built
    /// (<c>Snapshot.AtlasPassageChoice</c>: tabled under film compositing, where no object reaches into a ball, or where one
    /// does with curved-hit refinement on; else integrated).
    /// </summary>
    public AtlasPassage? Passage { get; init; }
    /// <summary>
    /// <see cref="Passage"/>, else the compositing mode's own (tabled for film, integrated per ray): what runs where the scene's
    /// geometry is unknown; a resolved config or built snapshot has <see cref="Passage"/> set from the geometry.
    /// </summary>
    public AtlasPassage EffectivePassage => Passage ?? (Compositing == AtlasCompositing.Film ? AtlasPassage.Tabled : AtlasPassage.Integrated);
    /// <summary>Width and height of each far-mouth film (equirectangular) when <see cref="Compositing"/> is <see cref="AtlasCompositing.Film"/>.</summary>
    public int FilmWidth { get; init; } = 512;
    public int FilmHeight { get; init; } = 256;

    /// <summary>Number of universes, the scene's own included.</summary>
    public int UniverseCount => Universes.Count + 1;
}

/// <summary>
/// One wormhole: the compact-flare profile (ρ, a, w; exactly flat beyond ρ + w/2) and its two mouths. Chart lengths; a
/// mouth's scale turns them into its universe's lengths.
/// </summary>
public sealed record WormholeDesc
{
    public double Rho { get; init; } = 1;
    public double HalfLength { get; init; }
    public double FlareWidth { get; init; } = 1;
    public MouthDesc A { get; init; } = new();
    public MouthDesc B { get; init; } = new() { Universe = 1 };
    /// <summary>Where error messages point (e.g. "atlas.wormholes[0]").</summary>
    public string Path { get; init; } = "wormhole";
}

/// <summary>Where a mouth sits: its universe, a rotation and translation (no scale), and a uniform scale.</summary>
public sealed record MouthDesc
{
    public int Universe { get; init; }
    public Affine3 Placement { get; init; } = Affine3.Identity;
    public double Scale { get; init; } = 1;
}
