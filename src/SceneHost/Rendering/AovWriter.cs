using System;
using System.Collections.Generic;
using System.IO;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>Writes film AOVs as NumPy arrays shaped (height, width[, 3]).</summary>
public static class AovWriter
{
    /// <summary>AOV names accepted by <c>--aov NAME=FILE.npy</c>, with what each holds.</summary>
    public static IReadOnlyDictionary<string, string> Names { get; } = new Dictionary<string, string>(StringComparer.Ordinal)
    {
        ["termination"] = "uint8 (H, W): 0 escaped, 1 hit, 2 max steps, 3 numerical failure, 4 horizon, 5 stopped, 6 no ray, 7 path depth, 8 crossing budget, 9 composited through a wormhole throat",
        ["path_length"] = "float32 (H, W): path length from the camera to the hit (geometry, or a metric scene's disk), −1 where nothing was hit",
        ["normal"] = "float32 (H, W, 3): world normal at the hit facing the ray (the disk's: its spin axis), 0 where nothing was hit",
        ["instance_id"] = "int32 (H, W): index of the hit instance in the --stats JSON's \"instances\" list, −1 where nothing was hit",
        ["steps"] = "int32 (H, W): integration steps taken by the ray",
        ["primitive_id"] = "int32 (H, W): index of the hit triangle in its mesh, −1 for analytic primitives and where nothing was hit",
        ["barycentrics"] = "float32 (H, W, 2): barycentric weights of the hit triangle's second and third corners, 0 where no triangle was hit",
        ["refinements"] = "int32 (H, W): segments of the pixel's rays refined on the true curved path (all samples)",
        ["frequency_ratio"] = "float32 (H, W): g = ν_obs/ν_emit of the disk or sky the ray ended on (1 in flat space), NaN on geometry, horizons and abandoned rays",
        ["universe"] = "uint8 (H, W): the universe the ray ended in: 0 the scene's own, 1 a wormhole's far side",
    };

    public static void Write(string name, string path, FilmBuffer film) => AtomicFileWriter.Write(path, Encoder(name, film));

    /// <summary>What <see cref="Write"/> puts in the file, for writing it as part of an <see cref="OutputSet"/>.</summary>
    public static Action<Stream> Encoder(string name, FilmBuffer film)
    {
        int h = film.Height, w = film.Width;
        return name switch
        {
            "termination" => s => NpyWriter.Write<byte>(s, film.Termination, [h, w]),
            "path_length" => s => NpyWriter.Write<float>(s, film.HitDistance, [h, w]),
            "normal" => s => NpyWriter.Write<float>(s, film.Normal, [h, w, 3]),
            "instance_id" => s => NpyWriter.Write<int>(s, film.InstanceId, [h, w]),
            "steps" => s => NpyWriter.Write<int>(s, film.StepCount, [h, w]),
            "primitive_id" => s => NpyWriter.Write<int>(s, film.PrimitiveId, [h, w]),
            "barycentrics" => s => NpyWriter.Write<float>(s, film.Barycentrics, [h, w, 2]),
            "refinements" => s => NpyWriter.Write<int>(s, film.RefinedSegments, [h, w]),
            "frequency_ratio" => s => NpyWriter.Write<float>(s, film.FrequencyRatio, [h, w]),
            "universe" => s => NpyWriter.Write<byte>(s, film.Universe, [h, w]),
            _ => throw new ArgumentException($"unknown AOV '{name}'; known AOVs: {string.Join(", ", Names.Keys)}."),
        };
    }
}
