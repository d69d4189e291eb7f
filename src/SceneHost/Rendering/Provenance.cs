using System.Collections.Generic;
using System.IO;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>
/// What every output that can carry text records about how it was made: the program and version, the scene, the
/// effective configuration and its hash, the rows finished and the command line. PNG text chunks, EXR string attributes,
/// FITS header cards and Radiance HDR header lines carry it; PFM and NPY have no place for it (their headers are fixed),
/// so the stats JSON and, for split renders, the part manifests hold it beside them.
/// </summary>
public static class Provenance
{
    /// <summary>The entry holding the canonical configuration text (several lines: formats without line breaks use <see cref="EffectiveConfig.Values"/>).</summary>
    public const string ConfigKey = "xprimeray.config";

    /// <summary>The entry holding the command line (<see cref="RenderRequest.CommandLine"/>), present when one is known.</summary>
    public const string CommandLineKey = "xprimeray.command_line";

    /// <summary>The entry holding the frame of an animated scene (<see cref="RenderRequest.Frame"/>), present for a frame of a sequence.</summary>
    public const string FrameKey = "xprimeray.frame";

    /// <summary>
    /// The PNG's own entry: the tone curve that made its 8-bit pixels. It is not part of the configuration (the linear
    /// outputs do not depend on it), so a PNG states it beside the configuration hash.
    /// </summary>
    public const string ToneCurveKey = "xprimeray.tonemap";

    /// <summary><paramref name="entries"/> and the PNG's tone curve after them: what a PNG's text chunks hold, in order.</summary>
    public static IReadOnlyList<KeyValuePair<string, string>> ForPng(IEnumerable<KeyValuePair<string, string>> entries, ToneCurve curve) =>
        [.. entries, new(ToneCurveKey, curve.ToString())];

    /// <summary>The entries, in the order PNG writes them.</summary>
    public static IReadOnlyList<KeyValuePair<string, string>> Entries(EffectiveConfig config, RenderRequest r, int rowsDone)
    {
        var list = new List<KeyValuePair<string, string>>
        {
            new("Software", $"{HeadlessRenderer.Software} {HeadlessRenderer.Version}"),
            new("Source", Path.GetFileName(r.ScenePath)),
            new("xprimeray.scene", config.Scene.Name),
            new("xprimeray.integrator", config.Integrator),
            new("xprimeray.spp", config.Values["film.spp"]),
            new("xprimeray.seed", config.Values["film.seed"]),
            new("xprimeray.config_hash", config.Hash),
            new(ConfigKey, config.CanonicalText),
            new("xprimeray.rows", $"{rowsDone}/{config.Scene.Camera.Height}"),
        };
        if (r.Frame is { } frame) list.Add(new(FrameKey, frame.ToString(System.Globalization.CultureInfo.InvariantCulture)));
        if (r.CommandLine is { } command) list.Add(new(CommandLineKey, command));
        return list;
    }
}
