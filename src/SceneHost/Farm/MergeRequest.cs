using System.Collections.Generic;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>One merge: the parts (manifests or part files) and the whole image's outputs, named as <c>render</c> names them.</summary>
public sealed record MergeRequest
{
    public required IReadOnlyList<string> Parts { get; init; }
    /// <summary>The 8-bit sRGB PNG (must end in .png).</summary>
    public required string OutputPng { get; init; }
    /// <summary>Optional linear float image (.pfm or .hdr).</summary>
    public string? OutputLinear { get; init; }
    /// <summary>AOV name → .npy path.</summary>
    public IReadOnlyDictionary<string, string> Aovs { get; init; } = new Dictionary<string, string>();
    /// <summary>AOVs stored inside an .exr or .fits linear image (<c>--aov NAME</c> without a file).</summary>
    public IReadOnlyList<string> EmbeddedAovs { get; init; } = [];
    /// <summary>Precision of an .exr linear image's R, G, B channels.</summary>
    public SampleType ExrSampleType { get; init; } = SampleType.Half;
    public ToneCurve ToneCurve { get; init; } = ToneCurve.AcesFitted;
    /// <summary>Seconds to wait for parts that are not on disk yet (a merge started beside its render tasks); 0: none.</summary>
    public double WaitSeconds { get; init; }
    public System.Action<string>? Log { get; init; }
    /// <summary>
    /// The options given explicitly that shape how the merge encodes the image (<c>--tonemap</c>, <c>--exr-precision</c>):
    /// frames parts encode their frames themselves, so a frames merge refuses them.
    /// </summary>
    public IReadOnlyList<string> EncodingOptionsGiven { get; init; } = [];
}
