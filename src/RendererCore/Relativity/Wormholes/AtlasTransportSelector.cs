using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>Builds the wormhole-atlas transport of a scene with an <see cref="AtlasDesc"/>: compact-flare wormholes, DOPRI5 inside the mouths.</summary>
public static class AtlasTransportSelector
{
    /// <summary>The scene graph of <paramref name="atlas"/>.</summary>
    /// <exception cref="MetricSetupException">A wormhole or mouth is malformed, or mouths overlap; the message names the wormhole.</exception>
    public static WormholeSceneGraph<CompactFlareProfile> Graph(AtlasDesc atlas)
    {
        var charts = new List<WormholeChart<CompactFlareProfile>>();
        foreach (WormholeDesc w in atlas.Wormholes)
        {
            try
            {
                charts.Add(new WormholeChart<CompactFlareProfile>(new CompactFlareProfile(w.Rho, w.HalfLength, w.FlareWidth), double.NaN,
                    new MouthPlacement(w.A.Universe, w.A.Placement, w.A.Scale), new MouthPlacement(w.B.Universe, w.B.Placement, w.B.Scale)));
            }
            catch (ArgumentException e) { throw new MetricSetupException($"{w.Path}: {e.Message}", e); }
        }
        try { return new WormholeSceneGraph<CompactFlareProfile>(atlas.UniverseCount, charts); }
        catch (ArgumentException e) { throw new MetricSetupException($"atlas: {e.Message}", e); }
    }

    /// <summary>
    /// The transport for <paramref name="snapshot"/>'s camera: with the atlas's compositing and passage, or, without
    /// <paramref name="allowCompositing"/> (single-ray traces), per ray and integrated.
    /// </summary>
    /// <exception cref="MetricSetupException">As <see cref="Graph"/>, or the camera stands inside a throat (within ρ·scale of a mouth's centre).</exception>
    public static WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>> Build(SceneSnapshot snapshot, bool allowCompositing = true)
    {
        AtlasDesc atlas = snapshot.Atlas?.Desc ?? throw new ArgumentException("the snapshot has no atlas", nameof(snapshot));
        WormholeSceneGraph<CompactFlareProfile> graph = Graph(atlas);
        Double3 camera = snapshot.Camera.WorldFromCamera.T;
        foreach (WormholeChart<CompactFlareProfile> w in graph.Wormholes)
            for (int side = 1; side >= -1; side -= 2)
            {
                MouthPlacement m = w.Mouth(side);
                if (m.Universe == atlas.CameraUniverse && Double3.Distance(camera, m.Centre) <= w.Metric.Profile.Rho * m.Scale)
                    throw new MetricSetupException($"the camera at {camera} is inside a wormhole's throat (within ρ·scale = {w.Metric.Profile.Rho * m.Scale:R} of the mouth at {m.Centre}), where no space exists; move it out");
            }
        try
        {
            return new WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>(graph, Settings(atlas), atlas.CameraUniverse, atlas.CrossingBudget,
                atlas.EscapeRadius, composite: allowCompositing && atlas.Compositing == AtlasCompositing.Film,
                tabled: allowCompositing && atlas.EffectivePassage == AtlasPassage.Tabled, occupied: snapshot.Atlas.OccupiedMouths);
        }
        catch (ArgumentException e) { throw new MetricSetupException($"atlas: {e.Message}", e); }
    }

    /// <summary>
    /// The per-ray transport of the compositing film of <paramref name="graph"/>'s mouth on <paramref name="side"/> of
    /// wormhole <paramref name="wormhole"/>: rays from that mouth's centre, started outside its ball, with the crossing budget
    /// less the throat the composited ray already passed; <paramref name="occupied"/> (null: none) marks the mouths an object
    /// reaches into (<see cref="AtlasSnapshot.OccupiedMouths"/>).
    /// </summary>
    public static MouthFilmTransport<CompactFlareProfile, DormandPrince5<RayState4>> ForMouthFilm(AtlasDesc atlas, WormholeSceneGraph<CompactFlareProfile> graph,
        int wormhole, int side, bool[]? occupied = null)
    {
        ref readonly WormholeChart<CompactFlareProfile> w = ref graph.Wormhole(wormhole);
        var inner = new WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>(graph, Settings(atlas), w.Mouth(side).Universe,
            Math.Max(0, atlas.CrossingBudget - 1), atlas.EscapeRadius, tabled: atlas.EffectivePassage == AtlasPassage.Tabled, occupied: occupied);
        return new MouthFilmTransport<CompactFlareProfile, DormandPrince5<RayState4>>(inner, w.WorldRadius(side));
    }

    private static GeodesicSettings Settings(AtlasDesc atlas) =>
        new(atlas.Tolerance, initialStep: 1e-3, minStep: 1e-10, maxStep: 1e3, maxStepFractionOfRadius: 0.1, maxSteps: 100_000);

    /// <summary>Hands the scene's atlas transport to <paramref name="consumer"/>.</summary>
    public static void Run<TConsumer>(SceneSnapshot snapshot, TConsumer consumer) where TConsumer : ITransportConsumer =>
        consumer.Run<WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>, AtlasSegmentStart>(Build(snapshot));
}
