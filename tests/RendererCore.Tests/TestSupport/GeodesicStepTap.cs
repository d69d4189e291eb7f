using System;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;

namespace XPrimeRay.RendererCore.Tests.TestSupport;

/// <summary>
/// Wraps a geodesic integrator and remembers, per thread, the start state and size of the last step it was asked
/// to take. GeodesicTransport creates its integrator itself (default(TIntegrator)), so the record cannot live in the
/// instance; a sink reading <see cref="LastStart"/> when a segment arrives sees the accepted step that produced it
/// (the controller returns right after that step's call).
/// </summary>
public struct GeodesicStepTap<TInner> : IIntegrator<RayState4> where TInner : struct, IIntegrator<RayState4>
{
    [ThreadStatic] public static RayState4 LastStart;
    [ThreadStatic] public static double LastStep;

#pragma warning disable CS0649 // never assigned: default-constructed, as the transport constructs its integrator
    private TInner _inner;
#pragma warning restore CS0649

    public readonly IntegratorKind Kind => _inner.Kind;
    public readonly int Order => _inner.Order;
    public readonly bool HasErrorEstimate => _inner.HasErrorEstimate;
    public readonly bool HasDenseOutput => _inner.HasDenseOutput;

    public RayState4 Step<TSystem>(ref TSystem system, in RayState4 y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<RayState4>
    {
        LastStart = y;
        LastStep = h;
        return _inner.Step(ref system, in y, h, absTol, relTol, out errorNorm);
    }

    public RayState4 Interpolate(double theta) => _inner.Interpolate(theta);

    public void Reset() => _inner.Reset();
}
