using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>Writes film AOVs as NumPy arrays shaped (height, width[, 3]).</summary>
public static class AovWriter
{
    /// <summary>AOV names accepted by <c>--aov NAME=FILE.npy</c>, with what each holds.</summary>
    public static IReadOnlyDictionary<string, string> Names { get; } = new Dictionary<string, string>(StringComparer.Ordinal)
    {
        ["termination"] = "uint8 (H, W): 0 escaped, 1 hit, 2 max steps, 3 numerical failure, 4 horizon, 5 stopped",
        ["path_length"] = "float32 (H, W): path length from the camera to the hit, −1 where nothing was hit",
        ["normal"] = "float32 (H, W, 3): world normal at the hit facing the ray, 0 where nothing was hit",
        ["instance_id"] = "int32 (H, W): index of the hit instance in the --stats JSON's \"instances\" list, −1 where nothing was hit",
        ["steps"] = "int32 (H, W): integration steps taken by the ray",
    };

    public static void Write(string name, string path, FilmBuffer film)
    {
        int h = film.Height, w = film.Width;
        switch (name)
        {
            case "termination": NpyWriter.WriteFile(path, film.Termination, h, w); break;
            case "path_length": NpyWriter.WriteFile(path, film.HitDistance, h, w); break;
            case "normal": NpyWriter.WriteFile(path, film.Normal, h, w, 3); break;
            case "instance_id": NpyWriter.WriteFile(path, film.InstanceId, h, w); break;
            case "steps": NpyWriter.WriteFile(path, film.StepCount, h, w); break;
            default: throw new ArgumentException($"unknown AOV '{name}'; known AOVs: {string.Join(", ", Names.Keys)}.");
        }
    }
}
