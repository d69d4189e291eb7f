namespace XPrimeRay.SceneHost.Output;

/// <summary>How exposure-scaled linear radiance is compressed into [0, 1] before sRGB encoding.</summary>
public enum ToneCurve
{
    /// <summary>No compression: values above 1 clip to white.</summary>
    Clamp,

    /// <summary>Reinhard's x / (1 + x) per channel.</summary>
    Reinhard,

    /// <summary>Narkowicz's 2015 rational fit to the ACES RRT+ODT, per channel. The fit is pre-exposed (input 1 → ≈0.8).</summary>
    AcesFitted,
}
