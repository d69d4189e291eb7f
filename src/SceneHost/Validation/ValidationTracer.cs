using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Validation;

/// <summary>Single rays through field-only scenes for the validation suites.</summary>
public static class ValidationTracer
{
    /// <summary>Fixed-step settings: gain 0 and boost 1 make every step exactly <paramref name="step"/> long.</summary>
    public static TransportSettings Settings(IntegratorKind kind, double step, double tolerance = 1e-10, int maxSteps = 1_000_000, double escapeRadius = 100) =>
        new(kind, tolerance, step, 1e-12, 1e3, 0, 1, 1, maxSteps, escapeRadius);

    public static SceneSnapshot Snapshot(params FieldSourceDesc[] fields) => SnapshotBuilder.Build(new SceneDescription { Fields = fields });

    /// <summary>Traces one ray; stops once the path is longer than <paramref name="stopAfter"/>.</summary>
    public static (TransportResult Result, List<RaySeg> Chain) Trace(SceneSnapshot snapshot, TransportSettings settings,
        Double3 origin, Double3 direction, double stopAfter = double.PositiveInfinity)
    {
        var run = new OneRay(new RayState3(origin, direction), stopAfter);
        TransportSelector.Run(snapshot, settings, run);
        return (run.Result, run.Chain);
    }

    private sealed class OneRay(RayState3 start, double stopAfter) : ITransportConsumer
    {
        public TransportResult Result;
        public readonly List<RaySeg> Chain = new();

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            var sink = new Tracing.SegmentListSink(Chain, stopAfter);
            Result = transport.Advance(start, ref sink);
        }
    }

}
