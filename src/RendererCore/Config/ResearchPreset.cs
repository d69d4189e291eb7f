namespace XPrimeRay.RendererCore.Config;

/// <summary>Research Mode presets (charter §14.2).</summary>
public enum ResearchPreset : byte
{
    /// <summary>Scene settings as authored; no tier is enforced.</summary>
    Off = 0,
    /// <summary>Tier-1 error-bounded transport, deterministic: for validation runs.</summary>
    Validate = 1,
    /// <summary>Tier-2 invariant-preserving transport at tight tolerance, deterministic: for figures meant to match papers.</summary>
    PaperMatch = 2,
    /// <summary>Tier-1 with a deliberately small step budget and every invariant check on: to find what breaks.</summary>
    StressTest = 3,
}

/// <summary>How much Research Mode reports.</summary>
public enum LogVerbosity : byte { Quiet = 0, Normal = 1, Verbose = 2 }

/// <summary>Integrator tiers (charter §14.3): what a render promises about its numerical error.</summary>
public enum IntegratorTier : byte
{
    /// <summary>Heuristic stepping, performance first; no promise.</summary>
    Tier0_Preview = 0,
    /// <summary>Embedded error control (RKF45/DOPRI5) with DtMin/DtMax enforced and MaxStepsPerRay capped.</summary>
    Tier1_ErrorBounded = 1,
    /// <summary>Invariant drift tracked and bounded (symplectic or projected), deterministic scheduling.</summary>
    Tier2_InvariantPreserving = 2,
}
