namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Implicit midpoint rule y₁ = y₀ + h·f((y₀ + y₁)/2), order 2, symplectic for every Hamiltonian system written in
/// canonical variables (not only separable ones, unlike <see cref="StormerVerlet{TState}"/>), time-reversible, and
/// exact for every quadratic first integral (e.g. an angular momentum x·p_y − y·p_x). For geodesics use it on
/// the Hamiltonian form, whose state is canonical (x^μ, p_μ); on the tangent form (x^μ, k^μ) it is only a
/// second-order method.
/// </summary>
/// <remarks>
/// The stage k = f(y₀ + (h/2)k) is found by fixed-point iteration from k = f(y₀) until the change of the midpoint
/// state is within <see cref="SolveTolerance"/> (absolute and relative, through
/// <see cref="IStateVector{TSelf}.ErrorNorm"/>), or it stops shrinking (rounding floor), or after
/// <see cref="MaxIterations"/>. Iteration converges when h·‖∂f/∂y‖ &lt; 2; each iteration costs one evaluation.
/// No error estimate. <see cref="Interpolate"/> is the start-slope quadratic fallback (local error O(h³)).
/// </remarks>
public struct ImplicitMidpoint<TState> : IIntegrator<TState> where TState : struct, IStateVector<TState>
{
    /// <summary>Absolute and relative tolerance of the stage solve.</summary>
    public const double SolveTolerance = 1e-14;
    /// <summary>Iteration cap per step.</summary>
    public const int MaxIterations = 60;

    private TState _y0, _f0, _y1;
    private double _h;
    private bool _hasStep;

    public readonly IntegratorKind Kind => IntegratorKind.ImplicitMidpoint;
    public readonly int Order => 2;
    public readonly bool HasErrorEstimate => false;
    public readonly bool HasDenseOutput => false;

    /// <summary>Fixed-point iterations of the most recent step (diagnostics).</summary>
    public int LastIterations { readonly get; private set; }

    /// <summary>Scaled norm of the last iteration's change (≤ 1: the solve met <see cref="SolveTolerance"/>).</summary>
    public double LastResidual { readonly get; private set; }

    public TState Step<TSystem>(ref TSystem system, in TState y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<TState>
    {
        TState f0 = system.Derivative(in y);
        double half = 0.5 * h;
        TState mid = y.AddScaled(in f0, half);
        double residual = double.PositiveInfinity;
        int iterations = 0;
        while (iterations < MaxIterations)
        {
            TState next = y.AddScaled(system.Derivative(in mid), half);
            iterations++;
            double change = next.ErrorNorm(next.AddScaled(in mid, -1.0), in mid, SolveTolerance, SolveTolerance);
            mid = next;
            // Past the rounding floor the change stops shrinking: more iterations would only shuffle the last bits.
            if (change <= 1.0 || !(change < residual)) { residual = change; break; }
            residual = change;
        }
        // y₁ = 2·mid − y₀ (the midpoint is the average of the end points).
        TState y1 = mid.AddScaled(mid.AddScaled(in y, -1.0), 1.0);
        _y0 = y; _f0 = f0; _y1 = y1; _h = h; _hasStep = true;
        LastIterations = iterations; LastResidual = residual;
        errorNorm = 0.0;
        return y1;
    }

    public readonly TState Interpolate(double theta) =>
        _hasStep ? StartSlopeInterpolation.Evaluate(in _y0, in _f0, in _y1, _h, theta) : default;

    public void Reset() => this = default;
}
