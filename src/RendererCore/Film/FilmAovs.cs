using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Every AOV a film holds, in the order outputs list them. Add an AOV here and every writer and doc follows.</summary>
public static class FilmAovs
{
    public static IReadOnlyList<FilmAov> All { get; } =
    [
        new("termination", AovKind.Code, "", "why the ray stopped: " + TerminationCodes.Summary + ".", f => f.Termination),
        new("path_length", AovKind.Real, "", "path length from the camera to the hit (geometry, or a metric scene's disk); −1 where nothing was hit.", f => f.HitDistance),
        new("normal", AovKind.Real, "XYZ", "world normal at the hit, facing the ray (the disk's: its spin axis); 0 where nothing was hit.", f => f.Normal),
        new("instance_id", AovKind.Id, "", "index of the hit instance in the --stats JSON's \"instances\" list; −1 where nothing was hit.", f => f.InstanceId),
        new("steps", AovKind.Count, "", "integration steps the ray took, up to its end or first hit.", f => f.StepCount),
        new("primitive_id", AovKind.Id, "", "index of the hit triangle in its mesh; −1 for analytic primitives and where nothing was hit.", f => f.PrimitiveId),
        new("barycentrics", AovKind.Real, "UV", "barycentric weights of the hit triangle's second and third corners; 0 where no triangle was hit.", f => f.Barycentrics),
        new("refinements", AovKind.Count, "", "segments of the pixel's rays refined on the true curved path (all samples).", f => f.RefinedSegments, SummedOverSamples: true),
        new("frequency_ratio", AovKind.Real, "", "g = ν_obs/ν_emit of the disk or sky the ray ended on (1 in flat space); NaN on geometry, horizons and abandoned rays.", f => f.FrequencyRatio),
        new("universe", AovKind.Code, "", "the universe the ray hit or ended in: 0 the scene's own, 1 beyond a wormhole metric's throat; in a scene with an \"atlas\", that universe's number.", f => f.Universe),
    ];

    private static readonly Dictionary<string, FilmAov> ByName = All.ToDictionary(a => a.Name, StringComparer.Ordinal);

    /// <summary>The AOV called <paramref name="name"/>, or null.</summary>
    public static FilmAov? Find(string name) => ByName.GetValueOrDefault(name);

    /// <summary>The AOV called <paramref name="name"/>; an unknown name is an <see cref="ArgumentException"/> that lists the known ones.</summary>
    public static FilmAov Get(string name) => Find(name) ?? throw new ArgumentException(UnknownMessage(name));

    /// <summary>"unknown AOV 'x'; known AOVs: termination, path_length, …."</summary>
    public static string UnknownMessage(string name) => $"unknown AOV '{name}'; known AOVs: {string.Join(", ", All.Select(a => a.Name))}.";
}
