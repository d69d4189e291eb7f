using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// A <see cref="RayState4"/> integrator that runs <typeparamref name="TInner"/> (the same generic method, e.g.
/// <see cref="DormandPrince5{TState}"/>) on <see cref="ScalarRayState4"/>: no SIMD intrinsics anywhere on the step path,
/// so GPU kernel compilers accept it, with results bit-identical to <typeparamref name="TInner"/> on <see cref="RayState4"/>.
/// The CPU renderer keeps the lane-parallel state; GPU backends instantiate the transports with this.
/// </summary>
public struct ScalarStateIntegrator<TInner> : IIntegrator<RayState4> where TInner : struct, IIntegrator<ScalarRayState4>
{
    private TInner _inner = default;

    public ScalarStateIntegrator() { }

    public readonly IntegratorKind Kind => _inner.Kind;
    public readonly int Order => _inner.Order;
    public readonly bool HasErrorEstimate => _inner.HasErrorEstimate;
    public readonly bool HasDenseOutput => _inner.HasDenseOutput;

    public RayState4 Step<TSystem>(ref TSystem system, in RayState4 y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<RayState4>
    {
        var scalar = new ScalarSystem<TSystem>(system);
        RayState4 next = _inner.Step(ref scalar, new ScalarRayState4(in y), h, absTol, relTol, out errorNorm).State;
        system = scalar.Inner;
        return next;
    }

    public RayState4 Interpolate(double theta) => _inner.Interpolate(theta).State;

    public void Reset() => _inner.Reset();

    /// <summary>The wrapped system seen on <see cref="ScalarRayState4"/>.</summary>
    private struct ScalarSystem<TSystem>(TSystem inner) : IOdeSystem<ScalarRayState4> where TSystem : struct, IOdeSystem<RayState4>
    {
        public TSystem Inner = inner;

        public ScalarRayState4 Derivative(in ScalarRayState4 y) => new(Inner.Derivative(y.State));
    }
}
