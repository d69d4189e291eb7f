using System;
using System.Collections.Generic;
using System.Linq;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// What each <see cref="TerminationCode"/> means, declared once: the termination AOV's description, `trace --json`
/// readers and the generated table in docs/OUTPUTS.md read it. A code without an entry fails the test beside it.
/// </summary>
public static class TerminationCodes
{
    /// <summary>Code, the short label outputs use, and its meaning.</summary>
    public readonly record struct Entry(TerminationCode Code, string Label, string Meaning);

    public static IReadOnlyList<Entry> All { get; } =
    [
        new(TerminationCode.Escaped, "escaped", "left the scene: beyond the escape radius, or no field and no geometry ahead."),
        new(TerminationCode.Hit, "hit", "hit scene geometry, or a metric scene's disk."),
        new(TerminationCode.MaxSteps, "max steps", "ran out of integration steps (`render.maxSteps`; `metric.maxSteps` in metric scenes)."),
        new(TerminationCode.NumericalFailure, "numerical failure", "a non-finite state, or n ≤ 0."),
        new(TerminationCode.Horizon, "horizon", "crossed a black hole's horizon."),
        new(TerminationCode.Stopped, "stopped", "the segment consumer stopped the transport (a segment budget)."),
        new(TerminationCode.NoRay, "no ray", "the camera has no ray for the film point (outside a fisheye's image circle): no light."),
        new(TerminationCode.PathDepth, "path depth", "a mirror or glass branch reached `render.maxPathDepth` surfaces: it adds no light."),
        new(TerminationCode.CrossingBudget, "crossing budget", "would pass more wormhole throats than `atlas.crossingBudget` allows (a loop of mouths)."),
        new(TerminationCode.Composited, "composited", "passed a wormhole throat under `atlas.compositing: \"film\"` and took its colour from the far mouth's film."),
    ];

    /// <summary>The entry of <paramref name="code"/>.</summary>
    public static Entry Of(TerminationCode code) => All.First(e => e.Code == code);

    /// <summary>"0 escaped, 1 hit, …, 8 crossing budget".</summary>
    public static string Summary => string.Join(", ", All.Select(e => $"{(byte)e.Code} {e.Label}"));
}
