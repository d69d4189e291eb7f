using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport.AnalyticBend;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>Receives the concrete transport chosen for a frame (generic visitor: one instantiation per choice).</summary>
public interface ITransportConsumer
{
    void Run<TTransport>(TTransport transport) where TTransport : struct, IRayTransport;
}

/// <summary>
/// Maps runtime settings (transport mode, integrator, cached grid or analytic field) to one concrete,
/// fully specialised transport type — the only switch, made once per frame rather than per step.
/// </summary>
public static class TransportSelector
{
    public static void Run<TConsumer>(SceneSnapshot snapshot, TConsumer consumer) where TConsumer : ITransportConsumer =>
        Run(snapshot, TransportSettings.From(snapshot.Render), consumer);

    public static void Run<TConsumer>(SceneSnapshot snapshot, TransportSettings settings, TConsumer consumer)
        where TConsumer : ITransportConsumer
    {
        RenderSettingsDesc r = snapshot.Render;
        if (r.Transport == TransportMode.AnalyticBend)
        {
            consumer.Run(new AnalyticBendTransport(r.BendBeta, r.BendGamma, r.BendScale, FieldCentroid(snapshot), settings));
            return;
        }
        var volumes = FieldVolumes.Of(snapshot);
        if (snapshot.FieldGrid is { } grid) WithIntegrator(grid.AsField(), settings, volumes, consumer);
        else WithIntegrator(snapshot.FieldSystem, settings, volumes, consumer);
    }

    private static void WithIntegrator<TField, TConsumer>(TField field, TransportSettings s, FieldVolumes v, TConsumer c)
        where TField : struct, IRefractiveIndexField where TConsumer : ITransportConsumer
    {
        switch (s.Integrator)
        {
            case IntegratorKind.Euler: c.Run(new GrinRayTransport<TField, Euler<GrinState>>(field, s, v)); break;
            case IntegratorKind.Midpoint: c.Run(new GrinRayTransport<TField, Midpoint<GrinState>>(field, s, v)); break;
            case IntegratorKind.RK4: c.Run(new GrinRayTransport<TField, RungeKutta4<GrinState>>(field, s, v)); break;
            case IntegratorKind.RKF45: c.Run(new GrinRayTransport<TField, RungeKuttaFehlberg45<GrinState>>(field, s, v)); break;
            case IntegratorKind.DOPRI5: c.Run(new GrinRayTransport<TField, DormandPrince5<GrinState>>(field, s, v)); break;
            case IntegratorKind.Verlet: c.Run(new GrinRayTransport<TField, StormerVerlet<GrinState>>(field, s, v)); break;
            default: throw new ArgumentOutOfRangeException(nameof(s), s.Integrator, "Unknown integrator.");
        }
    }

    private static Double3? FieldCentroid(SceneSnapshot snapshot)
    {
        if (snapshot.FieldRegion.IsEmpty) return null;
        Double3 sum = default;
        int n = 0;
        for (int i = 0; i < snapshot.Fields.Count; i++)
        {
            if ((snapshot.Fields.Flags[i] & FieldFlags.Disabled) != 0) continue;
            sum += snapshot.Fields.WorldFromLocal[i].T;
            n++;
        }
        return n > 0 ? sum / n : null;
    }
}
