using System;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Tests.Integrators;

/// <summary>Isotropic 2-D oscillator H = |p|²/2 + ω²|q|²/2 (separable, linear, solvable in closed form).</summary>
public struct HarmonicOscillator : IOdeSystem<PhaseState>
{
    public readonly double Omega;

    public HarmonicOscillator(double omega) { Omega = omega; }

    public readonly PhaseState Derivative(in PhaseState y)
    {
        double w2 = Omega * Omega;
        return new PhaseState(y.Px, y.Py, -w2 * y.Qx, -w2 * y.Qy);
    }

    public readonly double Energy(in PhaseState y) =>
        0.5 * (y.Px * y.Px + y.Py * y.Py) + 0.5 * Omega * Omega * (y.Qx * y.Qx + y.Qy * y.Qy);

    /// <summary>Exact flow: q(t) = q0·cos ωt + (p0/ω)·sin ωt, p(t) = −q0·ω·sin ωt + p0·cos ωt.</summary>
    public readonly PhaseState Exact(in PhaseState y0, double t)
    {
        double c = Math.Cos(Omega * t), s = Math.Sin(Omega * t);
        return new PhaseState(
            y0.Qx * c + y0.Px / Omega * s, y0.Qy * c + y0.Py / Omega * s,
            -y0.Qx * Omega * s + y0.Px * c, -y0.Qy * Omega * s + y0.Py * c);
    }
}
