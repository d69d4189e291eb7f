using System.Diagnostics;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Tier-0 heuristic step control (charter §13.3): no error estimate, the step shrinks where the ray
/// bends. With h = L / (1 + g·κ·L) the turning angle per step, κ·h = κL / (1 + gκL), stays below 1/g
/// however strong the curvature, while nearly straight rays keep h ≈ L; where bending is negligible
/// (κ·L below <see cref="NegligibleBendThreshold"/>) the step is stretched by the low-curvature boost
/// to cross empty regions quickly. The result is clamped to [minStep, maxStep].
/// </summary>
public static class StepPolicy
{
    /// <summary>κ·L below which a step counts as straight and gets the low-curvature boost.</summary>
    public const double NegligibleBendThreshold = 1e-4;

    /// <summary>
    /// Step length for nominal length <paramref name="stepLength"/> (L) and local curvature bound
    /// <paramref name="curvature"/> (κ, 1/length; its magnitude is used). Requires minStep ≤ maxStep;
    /// a NaN curvature yields minStep, the cautious answer.
    /// </summary>
    public static double ComputeStep(double stepLength, double minStep, double maxStep, double adaptGain,
        double lowCurvatureBoost, double curvature)
    {
        Debug.Assert(minStep <= maxStep, "minStep must not exceed maxStep.");
        double kappa = curvature < 0.0 ? -curvature : curvature;
        double h = stepLength / (1.0 + adaptGain * kappa * stepLength);
        if (kappa * stepLength < NegligibleBendThreshold) h *= lowCurvatureBoost;
        if (h > maxStep) h = maxStep;
        if (!(h >= minStep)) h = minStep;
        return h;
    }
}
