using System;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Tests.Integrators;

/// <summary>Planar phase-space point (q, p) ∈ ℝ² × ℝ² for the oscillator and Kepler test systems.</summary>
public readonly struct PhaseState : IStateVector<PhaseState>
{
    public readonly double Qx, Qy, Px, Py;

    public PhaseState(double qx, double qy, double px, double py) { Qx = qx; Qy = qy; Px = px; Py = py; }

    public PhaseState AddScaled(in PhaseState d, double h) =>
        new(Qx + h * d.Qx, Qy + h * d.Qy, Px + h * d.Px, Py + h * d.Py);

    public PhaseState PositionPart() => new(Qx, Qy, 0, 0);

    public PhaseState MomentumPart() => new(0, 0, Px, Py);

    public double ErrorNorm(in PhaseState error, in PhaseState other, double absTol, double relTol) =>
        Math.Max(
            Math.Max(Scaled(error.Qx, Qx, other.Qx, absTol, relTol), Scaled(error.Qy, Qy, other.Qy, absTol, relTol)),
            Math.Max(Scaled(error.Px, Px, other.Px, absTol, relTol), Scaled(error.Py, Py, other.Py, absTol, relTol)));

    /// <summary>Max-norm distance, the error measure used by the tests.</summary>
    public double DistanceTo(in PhaseState o) =>
        Math.Max(Math.Max(Math.Abs(Qx - o.Qx), Math.Abs(Qy - o.Qy)), Math.Max(Math.Abs(Px - o.Px), Math.Abs(Py - o.Py)));

    public override string ToString() => $"q=({Qx:R}, {Qy:R}) p=({Px:R}, {Py:R})";

    private static double Scaled(double e, double a, double b, double absTol, double relTol) =>
        Math.Abs(e) / (absTol + relTol * Math.Max(Math.Abs(a), Math.Abs(b)));

    public readonly bool SameBits(in PhaseState other) => StateComparison.SameBytes(in this, in other);
}
