using System;
using System.Collections.Generic;
using System.Linq;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Film;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// The per-pixel arrays of a <see cref="FilmBuffer"/> that the final outputs are made of (the PNG and float image from
/// <see cref="Radiance"/>, the AOVs from the rest), by the section names a part file stores them under.
/// </summary>
public static class FilmChannels
{
    /// <summary>A film array: its section name, values per pixel and bytes per value.</summary>
    public readonly record struct Channel(string Name, int Components, int ElementBytes, BytesOf Bytes);

    /// <summary>A film array seen as bytes, without copying.</summary>
    public delegate Span<byte> BytesOf(FilmBuffer film);

    public const string Radiance = "radiance";
    public const string Refinements = "refinements";
    public const string SampleCount = "sample_count";
    /// <summary>One sample's radiance over the whole film: 3 doubles per pixel (samples split).</summary>
    public const string Sample = "sample";

    /// <summary>The arrays written from sample 0 of each pixel: the AOVs that describe one sample (<see cref="FilmAovs"/>).</summary>
    public static IReadOnlyList<Channel> FirstSample { get; } =
        FilmAovs.All.Where(a => !a.SummedOverSamples).Select(Of).ToArray();

    /// <summary>The arrays summed over all samples: the summed AOVs and the sample counts.</summary>
    public static IReadOnlyList<Channel> AllSamples { get; } =
        [.. FilmAovs.All.Where(a => a.SummedOverSamples).Select(Of), Of(SampleCount, 1, f => f.SampleCount)];

    /// <summary>The per-pixel mean radiance, 3 floats per pixel.</summary>
    public static Channel RadianceChannel { get; } = Of(Radiance, 3, f => f.Radiance);

    private static Channel Of(FilmAov aov) => aov.Kind switch
    {
        AovKind.Code => Of(aov.Name, aov.Components, f => (byte[])aov.Data(f)),
        AovKind.Count or AovKind.Id => Of(aov.Name, aov.Components, f => (int[])aov.Data(f)),
        _ => Of(aov.Name, aov.Components, f => (float[])aov.Data(f)),
    };

    private static Channel Of<T>(string name, int components, Func<FilmBuffer, T[]> array) where T : unmanaged =>
        new(name, components, Unsafe.SizeOf<T>(), f => MemoryMarshal.AsBytes(array(f).AsSpan()));
}
