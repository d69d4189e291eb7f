using System;

namespace XPrimeRay.RendererCore.Film;

/// <summary>What an AOV's values are, which fixes how every output format stores them.</summary>
public enum AovKind : byte
{
    /// <summary>A small code (uint8): stored as UINT in OpenEXR and FITS.</summary>
    Code,
    /// <summary>A count (int32): stored as UINT.</summary>
    Count,
    /// <summary>An index (int32, −1 for none): stored as FLOAT in OpenEXR and FITS (exact below 2²⁴), keeping the −1.</summary>
    Id,
    /// <summary>A real value (float32).</summary>
    Real,
}

/// <summary>
/// One AOV, declared once (<see cref="FilmAovs.All"/>): its name on the command line and in files, what its values are,
/// values per pixel and their component names, and where the film keeps it. The .npy, OpenEXR, FITS and part-file
/// writers, the `--aov` checks and the generated docs table (docs/OUTPUTS.md) all read this declaration.
/// </summary>
/// <param name="Name">The name users write (<c>--aov NAME=FILE.npy</c>) and the channel or extension name.</param>
/// <param name="Kind">Code, count, index or real.</param>
/// <param name="ComponentNames">One letter per value per pixel ("XYZ", "UV"), or empty for a single value.</param>
/// <param name="Meaning">What a value means, with its value where there is nothing (one sentence, for docs and help).</param>
/// <param name="Data">The film's array (row-major, row 0 at the top).</param>
/// <param name="SummedOverSamples">True when the value adds up every sample of the pixel; false when it describes sample 0.</param>
public sealed record FilmAov(string Name, AovKind Kind, string ComponentNames, string Meaning, Func<FilmBuffer, Array> Data, bool SummedOverSamples = false)
{
    /// <summary>Values per pixel.</summary>
    public int Components => Math.Max(1, ComponentNames.Length);

    /// <summary>The element type the film stores: byte for codes, int for counts and indices, float for reals.</summary>
    public Type ElementType => Kind switch { AovKind.Code => typeof(byte), AovKind.Count or AovKind.Id => typeof(int), _ => typeof(float) };

    /// <summary>The NumPy spelling of <see cref="ElementType"/>: uint8, int32 or float32.</summary>
    public string NumpyType => Kind switch { AovKind.Code => "uint8", AovKind.Count or AovKind.Id => "int32", _ => "float32" };
}
