namespace XPrimeRay.SceneHost.Farm;

/// <summary>How a render is cut into parts that separate machines render and <see cref="PartMerger"/> joins.</summary>
public enum SplitMode
{
    /// <summary>Contiguous bands of rows, every sample of each pixel: parts are independent, the partial holds final pixels.</summary>
    Tiles,
    /// <summary>Contiguous ranges of sample indices over the whole film: the partial holds each sample's radiance.</summary>
    Samples,
    /// <summary>Whole frames of an animated scene.</summary>
    Frames,
}
