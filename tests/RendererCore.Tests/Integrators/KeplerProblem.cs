using System;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Tests.Integrators;

/// <summary>
/// Planar Kepler problem H = |p|²/2 − 1/|q| (μ = 1) on the orbit with semi-major axis 1 and
/// eccentricity e, starting at perihelion at t = 0. Nonlinear and separable; the exact state at any
/// time comes from Kepler's equation, and the period is 2π.
/// </summary>
public struct KeplerProblem : IOdeSystem<PhaseState>
{
    public readonly double Eccentricity;

    public KeplerProblem(double eccentricity) { Eccentricity = eccentricity; }

    public readonly PhaseState Derivative(in PhaseState y)
    {
        double r2 = y.Qx * y.Qx + y.Qy * y.Qy;
        double inverseR3 = 1.0 / (r2 * Math.Sqrt(r2));
        return new PhaseState(y.Px, y.Py, -y.Qx * inverseR3, -y.Qy * inverseR3);
    }

    public static double Energy(in PhaseState y) =>
        0.5 * (y.Px * y.Px + y.Py * y.Py) - 1.0 / Math.Sqrt(y.Qx * y.Qx + y.Qy * y.Qy);

    public readonly PhaseState Start => Exact(0.0);

    /// <summary>Solves E − e·sin E = t by Newton, then q = (cos E − e, b·sin E), p = dq/dt.</summary>
    public readonly PhaseState Exact(double t)
    {
        double e = Eccentricity;
        double anomaly = e < 0.8 ? t : Math.PI;
        for (int i = 0; i < 100; i++)
        {
            double delta = (anomaly - e * Math.Sin(anomaly) - t) / (1.0 - e * Math.Cos(anomaly));
            anomaly -= delta;
            if (Math.Abs(delta) < 1e-15) break;
        }
        double b = Math.Sqrt(1.0 - e * e);
        double rate = 1.0 / (1.0 - e * Math.Cos(anomaly)); // dE/dt with mean motion 1
        return new PhaseState(Math.Cos(anomaly) - e, b * Math.Sin(anomaly),
            -Math.Sin(anomaly) * rate, b * Math.Cos(anomaly) * rate);
    }
}
