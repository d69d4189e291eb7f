using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Lets code generic over a transport type reach <see cref="GeodesicTransport{TMetric, TIntegrator}.AdvanceLanes{TFeed}"/>
/// where the transport is the one with a lane form (Kerr–Schild, DOPRI5): the type test folds away in specialised code,
/// so there is no boxing and no dispatch.
/// </summary>
public static class GeodesicLanes
{
    /// <summary>True when <typeparamref name="TTransport"/> integrates several rays per register on this CPU.</summary>
    public static bool Runs<TTransport>() =>
        typeof(TTransport) == typeof(GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>)
        && GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>.RunsLanes;

    /// <summary><paramref name="transport"/>'s <see cref="GeodesicTransport{TMetric, TIntegrator}.AdvanceLanes{TFeed}"/>.</summary>
    /// <exception cref="NotSupportedException"><typeparamref name="TTransport"/> is not the Kerr–Schild DOPRI5 geodesic transport.</exception>
    public static void Advance<TTransport, TFeed>(in TTransport transport, ref TFeed feed) where TTransport : struct where TFeed : struct, IGeodesicRayFeed
    {
        if (typeof(TTransport) != typeof(GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>))
            throw new NotSupportedException($"{typeof(TTransport).Name} has no lane-parallel form (only the Kerr–Schild DOPRI5 geodesic transport does)");
        Unsafe.As<TTransport, GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>>(ref Unsafe.AsRef(in transport)).AdvanceLanes(ref feed);
    }
}
