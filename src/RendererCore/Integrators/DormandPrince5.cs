using System;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Dormand–Prince 5(4) (Dormand &amp; Prince 1980): seven stages, propagates the <b>fifth-order</b>
/// solution (local extrapolation), embedded fourth-order error estimate. First-same-as-last: the last
/// stage f(y1) is reused as the first stage of the next step when it starts at y1, and f(y0) is reused
/// when a rejected step is retried from y0, so an accepted step costs six evaluations.
/// <see cref="Interpolate"/> is the fourth-order continuous extension of Hairer, Nørsett &amp; Wanner
/// (Solving ODEs I, §II.6), whose local error is O(h⁵) anywhere inside the step.
/// </summary>
public struct DormandPrince5<TState> : IIntegrator<TState> where TState : struct, IStateVector<TState>
{
    // internal: the lane-parallel geodesic stepper uses the same tableau.
    internal const double A21 = 1.0 / 5.0;
    internal const double A31 = 3.0 / 40.0, A32 = 9.0 / 40.0;
    internal const double A41 = 44.0 / 45.0, A42 = -56.0 / 15.0, A43 = 32.0 / 9.0;
    internal const double A51 = 19372.0 / 6561.0, A52 = -25360.0 / 2187.0, A53 = 64448.0 / 6561.0, A54 = -212.0 / 729.0;
    internal const double A61 = 9017.0 / 3168.0, A62 = -355.0 / 33.0, A63 = 46732.0 / 5247.0, A64 = 49.0 / 176.0,
        A65 = -5103.0 / 18656.0;

    // Fifth-order weights (= row 7 of A, hence FSAL); b2 = b7 = 0.
    internal const double B1 = 35.0 / 384.0, B3 = 500.0 / 1113.0, B4 = 125.0 / 192.0, B5 = -2187.0 / 6784.0, B6 = 11.0 / 84.0;

    // e = b(5th) − b(4th); used as E1·(k1 + Σ (Ei/E1)·ki) because ErrorNorm is homogeneous in the error.
    internal const double E1 = 71.0 / 57600.0, E3 = -71.0 / 16695.0, E4 = 71.0 / 1920.0, E5 = -17253.0 / 339200.0,
        E6 = 22.0 / 525.0, E7 = -1.0 / 40.0;

    // Weights of the θ²(1−θ)² term of the continuous extension, stored likewise relative to D1.
    internal const double D1 = -12715105075.0 / 11282082432.0, D3 = 87487479700.0 / 32700410799.0,
        D4 = -10690763975.0 / 1880347072.0, D5 = 701980252875.0 / 199316789632.0, D6 = -1453857185.0 / 822651844.0,
        D7 = 69997945.0 / 29380423.0;

    private TState _y0, _y1, _k1, _k3, _k4, _k5, _k6, _k7;
    // Continuous-extension coefficients of the last step, built on its first Interpolate (rejected steps never need them).
    private TState _delta, _r3, _r4, _r5;
    private double _h;
    private bool _hasStep, _denseReady;

    public readonly IntegratorKind Kind => IntegratorKind.DOPRI5;
    public readonly int Order => 5;
    public readonly bool HasErrorEstimate => true;
    public readonly bool HasDenseOutput => true;

    public TState Step<TSystem>(ref TSystem system, in TState y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<TState>
    {
        TState k1;
        if (_hasStep && StateComparison.AreEqual(in y, in _y1)) k1 = _k7;
        else if (_hasStep && StateComparison.AreEqual(in y, in _y0)) k1 = _k1;
        else k1 = system.Derivative(in y);

        TState k2 = system.Derivative(y.AddScaled(in k1, h * A21));
        TState k3 = system.Derivative(y.AddScaled(in k1, h * A31).AddScaled(in k2, h * A32));
        TState k4 = system.Derivative(y.AddScaled(in k1, h * A41).AddScaled(in k2, h * A42).AddScaled(in k3, h * A43));
        TState k5 = system.Derivative(y.AddScaled(in k1, h * A51).AddScaled(in k2, h * A52).AddScaled(in k3, h * A53)
            .AddScaled(in k4, h * A54));
        TState k6 = system.Derivative(y.AddScaled(in k1, h * A61).AddScaled(in k2, h * A62).AddScaled(in k3, h * A63)
            .AddScaled(in k4, h * A64).AddScaled(in k5, h * A65));
        TState y1 = y.AddScaled(in k1, h * B1).AddScaled(in k3, h * B3).AddScaled(in k4, h * B4).AddScaled(in k5, h * B5)
            .AddScaled(in k6, h * B6);
        TState k7 = system.Derivative(in y1);

        TState errorDirection = k1.AddScaled(in k3, E3 / E1).AddScaled(in k4, E4 / E1).AddScaled(in k5, E5 / E1)
            .AddScaled(in k6, E6 / E1).AddScaled(in k7, E7 / E1);
        errorNorm = Math.Abs(h * E1) * y1.ErrorNorm(in errorDirection, in y, absTol, relTol);

        _y0 = y; _y1 = y1; _k1 = k1; _k3 = k3; _k4 = k4; _k5 = k5; _k6 = k6; _k7 = k7; _h = h;
        _hasStep = true; _denseReady = false;
        return y1;
    }

    /// <summary>
    /// y(θ) = y0 + θ·(Δ + (1−θ)·(r3 + θ·(r4 + (1−θ)·r5))) with Δ = y1 − y0, r3 = h·k1 − Δ,
    /// r4 = Δ − h·k7 − r3 and r5 = h·Σ dᵢ·kᵢ: matches y0, y1, f(y0) and f(y1) and is fourth order.
    /// The four coefficients are formed once per step, on the first call.
    /// </summary>
    public TState Interpolate(double theta)
    {
        if (!_hasStep) return default;
        if (theta <= 0.0) return _y0;
        if (theta >= 1.0) return _y1;
        if (!_denseReady) PrepareDenseOutput();
        double rest = 1.0 - theta;
        TState inner = _r4.AddScaled(in _r5, rest);
        inner = _r3.AddScaled(in inner, theta);
        inner = _delta.AddScaled(in inner, rest);
        return _y0.AddScaled(in inner, theta);
    }

    private void PrepareDenseOutput()
    {
        _delta = _y1.AddScaled(in _y0, -1.0);
        _r3 = _y0.AddScaled(in _k1, _h).AddScaled(in _y1, -1.0);
        _r4 = _delta.AddScaled(in _k7, -_h).AddScaled(in _r3, -1.0);
        TState direction = _k1.AddScaled(in _k3, D3 / D1).AddScaled(in _k4, D4 / D1).AddScaled(in _k5, D5 / D1)
            .AddScaled(in _k6, D6 / D1).AddScaled(in _k7, D7 / D1);
        _r5 = default(TState).AddScaled(in direction, _h * D1);
        _denseReady = true;
    }

    /// <summary>
    /// Adopts a step computed elsewhere (the lane-parallel geodesic stepper, which evaluates this method's stages for
    /// several rays at once): from then on <see cref="Interpolate"/> and the first-same-as-last reuse act as if
    /// <see cref="Step{TSystem}"/> had computed these stages.
    /// </summary>
    internal void Adopt(in TState y0, in TState y1, in TState k1, in TState k3, in TState k4, in TState k5, in TState k6, in TState k7, double h)
    {
        _y0 = y0; _y1 = y1; _k1 = k1; _k3 = k3; _k4 = k4; _k5 = k5; _k6 = k6; _k7 = k7; _h = h;
        _hasStep = true; _denseReady = false;
    }

    public void Reset() => this = default;
}
