using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>Writes film AOVs (<see cref="FilmAovs"/>) as NumPy arrays shaped (height, width[, components]).</summary>
public static class AovWriter
{
    /// <summary>AOV names accepted by <c>--aov NAME=FILE.npy</c>, with what each holds ("uint8 (H, W): …").</summary>
    public static IReadOnlyDictionary<string, string> Names { get; } =
        FilmAovs.All.ToDictionary(a => a.Name, Describe, StringComparer.Ordinal);

    /// <summary>"float32 (H, W, 3): world normal at the hit …": the array's type and shape, then its meaning.</summary>
    public static string Describe(FilmAov aov) =>
        $"{aov.NumpyType} (H, W{(aov.ComponentNames.Length > 0 ? ", " + aov.Components : "")}): {aov.Meaning}";

    public static void Write(string name, string path, FilmBuffer film) => AtomicFileWriter.Write(path, Encoder(name, film));

    /// <summary>What <see cref="Write"/> puts in the file, for writing it as part of an <see cref="OutputSet"/>.</summary>
    public static Action<Stream> Encoder(string name, FilmBuffer film)
    {
        FilmAov aov = FilmAovs.Get(name);
        int[] shape = aov.ComponentNames.Length > 0 ? [film.Height, film.Width, aov.Components] : [film.Height, film.Width];
        return aov.Data(film) switch
        {
            byte[] b => s => NpyWriter.Write<byte>(s, b, shape),
            int[] i => s => NpyWriter.Write<int>(s, i, shape),
            float[] f => s => NpyWriter.Write<float>(s, f, shape),
            var other => throw new InvalidOperationException($"AOV '{name}' is held as {other.GetType().Name}, which no writer takes."),
        };
    }
}
