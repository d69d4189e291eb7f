using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>Whose rest frame a relativistic camera sees with (its 4-velocity is the tetrad's e₀).</summary>
public enum ObserverKind : byte
{
    /// <summary>At rest in the chart: u ∝ ξ_t. Impossible inside an ergosphere (ξ_t is spacelike there).</summary>
    Static = 0,
    /// <summary>
    /// Zero angular momentum (FIDO): u ∝ ξ_t + ωξ_φ with ω = −g(ξ_t, ξ_φ)/g(ξ_φ, ξ_φ); co-rotates with the
    /// frame dragging and exists everywhere outside the horizon. Equals Static where there is no rotation.
    /// </summary>
    Zamo = 1,
    /// <summary>
    /// Moving on a prograde circular orbit about the spin axis: u ∝ ξ_t + Ωξ_φ with the Keplerian Ω of the
    /// orbit radius (a boosted tetrad: the sky shows aberration).
    /// </summary>
    Circular = 2,
}
