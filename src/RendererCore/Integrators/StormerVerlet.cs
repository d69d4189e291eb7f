namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Störmer–Verlet in kick–drift–kick form, order 2, symplectic and time-reversible:
/// p ← p + (h/2)·ṗ(y); q ← q + h·q̇(y½); p ← p + (h/2)·ṗ(y′), where ṗ is the
/// <see cref="IStateVector{TSelf}.MomentumPart"/> and q̇ the <see cref="IStateVector{TSelf}.PositionPart"/>
/// of f. This is the exact Störmer–Verlet map, with bounded energy error and no drift, only for
/// separable systems (q̇ depends on the momentum part only, ṗ on the position part only, e.g.
/// H = T(p) + V(q)); for other systems it is a consistent but only first-order splitting.
/// </summary>
/// <remarks>
/// Because ṗ of a separable system does not depend on p, the last kick's derivative (taken at
/// (q1, p½)) serves as the first kick of the next step when that starts at y1, so a continued step
/// costs two evaluations (three for the first step). No error estimate. <see cref="Interpolate"/> is
/// linear between the endpoints, which is exact for the position part (the drift is a straight
/// line) and a chord for the momentum part (whose true path is two half-kicks).
/// </remarks>
public struct StormerVerlet<TState> : IIntegrator<TState> where TState : struct, IStateVector<TState>
{
    private TState _y0, _firstKick, _y1, _lastKick;
    private bool _hasStep;

    public readonly IntegratorKind Kind => IntegratorKind.Verlet;
    public readonly int Order => 2;
    public readonly bool HasErrorEstimate => false;
    public readonly bool HasDenseOutput => false;

    public TState Step<TSystem>(ref TSystem system, in TState y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<TState>
    {
        TState firstKick;
        if (_hasStep && StateComparison.AreEqual(in y, in _y1)) firstKick = _lastKick;
        else if (_hasStep && StateComparison.AreEqual(in y, in _y0)) firstKick = _firstKick;
        else firstKick = system.Derivative(in y);

        double half = 0.5 * h;
        TState kicked = y.AddScaled(firstKick.MomentumPart(), half);
        TState drift = system.Derivative(in kicked).PositionPart();
        TState drifted = kicked.AddScaled(in drift, h);
        TState lastKick = system.Derivative(in drifted);
        TState y1 = drifted.AddScaled(lastKick.MomentumPart(), half);

        _y0 = y; _firstKick = firstKick; _y1 = y1; _lastKick = lastKick; _hasStep = true;
        errorNorm = 0.0;
        return y1;
    }

    public readonly TState Interpolate(double theta)
    {
        if (!_hasStep) return default;
        if (theta <= 0.0) return _y0;
        if (theta >= 1.0) return _y1;
        return _y0.AddScaled(_y1.AddScaled(in _y0, -1.0), theta);
    }

    public void Reset() => this = default;
}
