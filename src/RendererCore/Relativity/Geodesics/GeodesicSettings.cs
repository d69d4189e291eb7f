using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>Per-frame parameters of <see cref="GeodesicTransport{TMetric, TIntegrator}"/>.</summary>
public readonly struct GeodesicSettings
{
    /// <summary>Absolute and relative tolerance of the adaptive step controller (ignored by fixed-step methods).</summary>
    public readonly double Tolerance;
    /// <summary>
    /// Affine-parameter step bounds; <see cref="InitialStep"/> is the fixed step of RK4 and the smallest first trial of
    /// the adaptive methods (which start from a tenth of the radius when that is larger and the radius cap is on).
    /// </summary>
    public readonly double InitialStep, MinStep, MaxStep;
    /// <summary>
    /// Cap on each step's embedded length relative to the distance from the scene origin (e.g. 0.1: ≤ 10 % of r),
    /// so segments stay short where geometry and curvature live and long far away. 0 disables the cap.
    /// </summary>
    public readonly double MaxStepFractionOfRadius;
    public readonly int MaxSteps;
    /// <summary>Scene radius beyond which an outgoing ray counts as escaped.</summary>
    public readonly double EscapeRadius;
    /// <summary>
    /// Relative horizon safety margin: stop when r ≤ r₊(1 + margin), capped at nine tenths of the way from the horizon to the
    /// prograde photon orbit (<see cref="IMetricField.IsInsideHorizon"/>, <see cref="HorizonStop"/>).
    /// </summary>
    public readonly double HorizonMargin;
    /// <summary>Apply the null projection every this many steps (0: never).</summary>
    public readonly int ProjectEverySteps;
    /// <summary>
    /// +1 traces future-directed (k^t &gt; 0), −1 past-directed rays when launching from a scene ray. Camera rays
    /// are physically past-directed; in the ingoing Kerr–Schild chart future-directed rays cross the horizon
    /// cleanly while past-directed ones pile up against it (stopped by the margin).
    /// </summary>
    public readonly int TimeDirection;

    public GeodesicSettings(double tolerance = 1e-8, double initialStep = 1e-2, double minStep = 1e-10,
        double maxStep = 1e3, double maxStepFractionOfRadius = 0.1, int maxSteps = 100_000, double escapeRadius = 1e3,
        double horizonMargin = 1e-2, int projectEverySteps = 0, int timeDirection = -1)
    {
        if (!(tolerance > 0)) throw new ArgumentOutOfRangeException(nameof(tolerance));
        if (!(minStep > 0) || !(initialStep >= minStep) || !(maxStep >= initialStep))
            throw new ArgumentOutOfRangeException(nameof(minStep), "need 0 < minStep ≤ initialStep ≤ maxStep");
        if (!(maxStepFractionOfRadius >= 0)) throw new ArgumentOutOfRangeException(nameof(maxStepFractionOfRadius));
        if (maxSteps <= 0) throw new ArgumentOutOfRangeException(nameof(maxSteps));
        if (!(escapeRadius > 0)) throw new ArgumentOutOfRangeException(nameof(escapeRadius));
        if (!(horizonMargin >= 0)) throw new ArgumentOutOfRangeException(nameof(horizonMargin));
        if (projectEverySteps < 0) throw new ArgumentOutOfRangeException(nameof(projectEverySteps));
        if (timeDirection is not (1 or -1)) throw new ArgumentOutOfRangeException(nameof(timeDirection), "must be +1 or −1");
        Tolerance = tolerance; InitialStep = initialStep; MinStep = minStep; MaxStep = maxStep;
        MaxStepFractionOfRadius = maxStepFractionOfRadius; MaxSteps = maxSteps; EscapeRadius = escapeRadius;
        HorizonMargin = horizonMargin; ProjectEverySteps = projectEverySteps; TimeDirection = timeDirection;
    }
}
