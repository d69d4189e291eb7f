namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Explicit midpoint rule, order 2, two derivative evaluations per step. No error estimate;
/// <see cref="Interpolate"/> is the start-slope quadratic fallback (local error O(h³)).
/// </summary>
public struct Midpoint<TState> : IIntegrator<TState> where TState : struct, IStateVector<TState>
{
    private TState _y0, _f0, _y1;
    private double _h;
    private bool _hasStep;

    public readonly IntegratorKind Kind => IntegratorKind.Midpoint;
    public readonly int Order => 2;
    public readonly bool HasErrorEstimate => false;
    public readonly bool HasDenseOutput => false;

    public TState Step<TSystem>(ref TSystem system, in TState y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<TState>
    {
        TState k1 = system.Derivative(in y);
        TState k2 = system.Derivative(y.AddScaled(in k1, 0.5 * h));
        TState y1 = y.AddScaled(in k2, h);
        _y0 = y; _f0 = k1; _y1 = y1; _h = h; _hasStep = true;
        errorNorm = 0.0;
        return y1;
    }

    public readonly TState Interpolate(double theta) =>
        _hasStep ? StartSlopeInterpolation.Evaluate(in _y0, in _f0, in _y1, _h, theta) : default;

    public void Reset() => this = default;
}
