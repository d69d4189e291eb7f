using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>
/// The film as typed channels for the formats that hold several (OpenEXR, FITS): the radiance as R, G, B and each AOV
/// (<see cref="AovWriter.Names"/>) as one channel per component, named <c>NAME</c> or <c>NAME.X</c>/<c>.Y</c>/<c>.Z</c>
/// (<c>barycentrics.U</c>/<c>.V</c>), in the element type the film keeps it in.
/// </summary>
public static class FilmLayers
{
    /// <summary>R, G and B of the linear radiance, as <paramref name="type"/> (Half or Float).</summary>
    public static IReadOnlyList<ImageChannel> Radiance(FilmBuffer film, SampleType type) =>
        [new("R", type, film.Radiance, 3, 0), new("G", type, film.Radiance, 3, 1), new("B", type, film.Radiance, 3, 2)];

    /// <summary>
    /// The channels of AOV <paramref name="name"/>. Counts and codes are UInt; ids, which are −1 where nothing was hit,
    /// are Float (exact below 2²⁴ = 16,777,216, beyond any instance count and the triangle count of most meshes).
    /// </summary>
    public static IReadOnlyList<ImageChannel> Aov(string name, FilmBuffer film) => name switch
    {
        "termination" => [new(name, SampleType.UInt, film.Termination)],
        "path_length" => [new(name, SampleType.Float, film.HitDistance)],
        "normal" => Components(name, SampleType.Float, film.Normal, "XYZ"),
        "instance_id" => [new(name, SampleType.Float, film.InstanceId)],
        "steps" => [new(name, SampleType.UInt, film.StepCount)],
        "primitive_id" => [new(name, SampleType.Float, film.PrimitiveId)],
        "barycentrics" => Components(name, SampleType.Float, film.Barycentrics, "UV"),
        "refinements" => [new(name, SampleType.UInt, film.RefinedSegments)],
        "frequency_ratio" => [new(name, SampleType.Float, film.FrequencyRatio)],
        "universe" => [new(name, SampleType.UInt, film.Universe)],
        _ => throw new ArgumentException($"unknown AOV '{name}'; known AOVs: {string.Join(", ", AovWriter.Names.Keys)}."),
    };

    private static IReadOnlyList<ImageChannel> Components(string name, SampleType type, Array data, string suffixes) =>
        suffixes.Select((c, i) => new ImageChannel($"{name}.{c}", type, data, suffixes.Length, i)).ToArray();
}
