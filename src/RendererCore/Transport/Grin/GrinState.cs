using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// Integration state of the ray equation in its σ-parameterised (Hamiltonian) form: position x, optical
/// momentum p = n·dx/ds (|p| = n on the ray), and arc length s. Position part: x and s; momentum part: p.
/// </summary>
public struct GrinState : IStateVector<GrinState>
{
    public Double3 X;
    public Double3 P;
    public double S;

    public GrinState(Double3 x, Double3 p, double s) { X = x; P = p; S = s; }

    public readonly GrinState AddScaled(in GrinState d, double h) => new(X + d.X * h, P + d.P * h, S + d.S * h);
    public readonly GrinState PositionPart() => new(X, default, S);
    public readonly GrinState MomentumPart() => new(default, P, 0);

    public readonly double ErrorNorm(in GrinState error, in GrinState other, double absTol, double relTol)
    {
        double m = 0;
        m = Math.Max(m, Component(error.X.X, X.X, other.X.X, absTol, relTol));
        m = Math.Max(m, Component(error.X.Y, X.Y, other.X.Y, absTol, relTol));
        m = Math.Max(m, Component(error.X.Z, X.Z, other.X.Z, absTol, relTol));
        m = Math.Max(m, Component(error.P.X, P.X, other.P.X, absTol, relTol));
        m = Math.Max(m, Component(error.P.Y, P.Y, other.P.Y, absTol, relTol));
        m = Math.Max(m, Component(error.P.Z, P.Z, other.P.Z, absTol, relTol));
        return Math.Max(m, Component(error.S, S, other.S, absTol, relTol));
    }

    private static double Component(double e, double a, double b, double absTol, double relTol) =>
        Math.Abs(e) / (absTol + relTol * Math.Max(Math.Abs(a), Math.Abs(b)));

    public readonly bool IsFinite() => X.IsFinite() && P.IsFinite() && double.IsFinite(S);

    /// <summary>Bit-for-bit equality of all seven doubles, without spans so GPU kernels can run it.</summary>
    public readonly bool SameBits(in GrinState other) =>
        Same(X.X, other.X.X) && Same(X.Y, other.X.Y) && Same(X.Z, other.X.Z)
        && Same(P.X, other.P.X) && Same(P.Y, other.P.Y) && Same(P.Z, other.P.Z) && Same(S, other.S);

    private static bool Same(double a, double b) => BitConverter.DoubleToInt64Bits(a) == BitConverter.DoubleToInt64Bits(b);
}
