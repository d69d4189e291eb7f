using System;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Runge–Kutta–Fehlberg 4(5), six derivative evaluations per step. Propagates the <b>fourth-order</b>
/// solution, as Fehlberg designed the pair (so <see cref="Order"/> = 4 and the error estimate,
/// y5 − y4, measures the error of the state actually returned). A retry from the same start state
/// (after a rejection) reuses f(y0). <see cref="Interpolate"/> is the start-slope quadratic fallback.
/// </summary>
public struct RungeKuttaFehlberg45<TState> : IIntegrator<TState> where TState : struct, IStateVector<TState>
{
    private const double A21 = 1.0 / 4.0;
    private const double A31 = 3.0 / 32.0, A32 = 9.0 / 32.0;
    private const double A41 = 1932.0 / 2197.0, A42 = -7200.0 / 2197.0, A43 = 7296.0 / 2197.0;
    private const double A51 = 439.0 / 216.0, A52 = -8.0, A53 = 3680.0 / 513.0, A54 = -845.0 / 4104.0;
    private const double A61 = -8.0 / 27.0, A62 = 2.0, A63 = -3544.0 / 2565.0, A64 = 1859.0 / 4104.0, A65 = -11.0 / 40.0;

    // Fourth-order weights (propagated); b2 = b6 = 0.
    private const double B1 = 25.0 / 216.0, B3 = 1408.0 / 2565.0, B4 = 2197.0 / 4104.0, B5 = -1.0 / 5.0;

    // Error weights e = b(5th) − b(4th); e2 = 0. The estimate is built as E1·(k1 + Σ (Ei/E1)·ki) so that
    // no zero state is needed: ErrorNorm is positively homogeneous in its error argument.
    private const double E1 = 1.0 / 360.0, E3 = -128.0 / 4275.0, E4 = -2197.0 / 75240.0, E5 = 1.0 / 50.0, E6 = 2.0 / 55.0;

    private TState _y0, _f0, _y1;
    private double _h;
    private bool _hasStep;

    public readonly IntegratorKind Kind => IntegratorKind.RKF45;
    public readonly int Order => 4;
    public readonly bool HasErrorEstimate => true;
    public readonly bool HasDenseOutput => false;

    public TState Step<TSystem>(ref TSystem system, in TState y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<TState>
    {
        TState k1 = _hasStep && StateComparison.AreEqual(in y, in _y0) ? _f0 : system.Derivative(in y);
        TState k2 = system.Derivative(y.AddScaled(in k1, h * A21));
        TState k3 = system.Derivative(y.AddScaled(in k1, h * A31).AddScaled(in k2, h * A32));
        TState k4 = system.Derivative(y.AddScaled(in k1, h * A41).AddScaled(in k2, h * A42).AddScaled(in k3, h * A43));
        TState k5 = system.Derivative(y.AddScaled(in k1, h * A51).AddScaled(in k2, h * A52).AddScaled(in k3, h * A53)
            .AddScaled(in k4, h * A54));
        TState k6 = system.Derivative(y.AddScaled(in k1, h * A61).AddScaled(in k2, h * A62).AddScaled(in k3, h * A63)
            .AddScaled(in k4, h * A64).AddScaled(in k5, h * A65));

        TState y1 = y.AddScaled(in k1, h * B1).AddScaled(in k3, h * B3).AddScaled(in k4, h * B4).AddScaled(in k5, h * B5);

        TState errorDirection = k1.AddScaled(in k3, E3 / E1).AddScaled(in k4, E4 / E1).AddScaled(in k5, E5 / E1)
            .AddScaled(in k6, E6 / E1);
        errorNorm = Math.Abs(h * E1) * y1.ErrorNorm(in errorDirection, in y, absTol, relTol);

        _y0 = y; _f0 = k1; _y1 = y1; _h = h; _hasStep = true;
        return y1;
    }

    public readonly TState Interpolate(double theta) =>
        _hasStep ? StartSlopeInterpolation.Evaluate(in _y0, in _f0, in _y1, _h, theta) : default;

    public void Reset() => this = default;
}
