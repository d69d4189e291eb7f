namespace XPrimeRay.RendererCore.Config;

/// <summary>The Research Mode switchboard (charter §14.2).</summary>
public sealed record ResearchModeConfig
{
    /// <summary>Master toggle: off means the scene's settings are used as authored.</summary>
    public bool Enabled { get; init; }
    public ResearchPreset Preset { get; init; } = ResearchPreset.Off;
    public LogVerbosity Verbosity { get; init; } = LogVerbosity.Normal;
    /// <summary>Fixed work order, no unseeded randomness, order-independent reductions (charter §14.4).</summary>
    public bool DeterministicMode { get; init; }
    /// <summary>The tier to enforce; null takes the preset's tier.</summary>
    public IntegratorTier? Tier { get; init; }
}
