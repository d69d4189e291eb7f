namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Forward Euler, order 1, one derivative evaluation per step. For debugging and as a convergence
/// baseline only: it is neither accurate nor energy-preserving. No error estimate; <see cref="Interpolate"/>
/// is linear (the start-slope quadratic degenerates to a line for this method).
/// </summary>
public struct Euler<TState> : IIntegrator<TState> where TState : struct, IStateVector<TState>
{
    private TState _y0, _f0, _y1;
    private double _h;
    private bool _hasStep;

    public readonly IntegratorKind Kind => IntegratorKind.Euler;
    public readonly int Order => 1;
    public readonly bool HasErrorEstimate => false;
    public readonly bool HasDenseOutput => false;

    public TState Step<TSystem>(ref TSystem system, in TState y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<TState>
    {
        TState f0 = system.Derivative(in y);
        TState y1 = y.AddScaled(in f0, h);
        _y0 = y; _f0 = f0; _y1 = y1; _h = h; _hasStep = true;
        errorNorm = 0.0;
        return y1;
    }

    public readonly TState Interpolate(double theta) =>
        _hasStep ? StartSlopeInterpolation.Evaluate(in _y0, in _f0, in _y1, _h, theta) : default;

    public void Reset() => this = default;
}
