using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>
/// The film as typed channels for the formats that hold several (OpenEXR, FITS): the radiance as R, G, B and each AOV
/// (<see cref="FilmAovs"/>) as one channel per component, named <c>NAME</c> or <c>NAME.X</c>/<c>.Y</c>/<c>.Z</c>
/// (<c>barycentrics.U</c>/<c>.V</c>), in the element type the film keeps it in.
/// </summary>
public static class FilmLayers
{
    /// <summary>R, G and B of the linear radiance, as <paramref name="type"/> (Half or Float).</summary>
    public static IReadOnlyList<ImageChannel> Radiance(FilmBuffer film, SampleType type) =>
        [new("R", type, film.Radiance, 3, 0), new("G", type, film.Radiance, 3, 1), new("B", type, film.Radiance, 3, 2)];

    /// <summary>
    /// The channels of AOV <paramref name="name"/>. Codes and counts are UInt; indices, which are −1 where nothing was hit,
    /// are Float (exact below 2²⁴ = 16,777,216, beyond any instance count and the triangle count of most meshes).
    /// </summary>
    public static IReadOnlyList<ImageChannel> Aov(string name, FilmBuffer film)
    {
        FilmAov aov = FilmAovs.Get(name);
        SampleType type = aov.Kind switch { AovKind.Code or AovKind.Count => SampleType.UInt, _ => SampleType.Float };
        Array data = aov.Data(film);
        return aov.ComponentNames.Length == 0 ? [new(name, type, data)] : Components(name, type, data, aov.ComponentNames);
    }

    private static IReadOnlyList<ImageChannel> Components(string name, SampleType type, Array data, string suffixes) =>
        suffixes.Select((c, i) => new ImageChannel($"{name}.{c}", type, data, suffixes.Length, i)).ToArray();
}
