using System.Collections.Generic;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>
/// Passes a traced ray's segments and start states on to <typeparamref name="TInner"/>, noting the interface loss each
/// segment started with (GRIN start states carry it, <see cref="RayState3.InterfaceLoss"/>): the loss before and after
/// an index jump gives the weights of its two branches. Single rays only.
/// </summary>
internal struct InterfaceEventSink<TStart, TInner> : ISegmentSink, ISegmentStartSink<TStart>
    where TStart : struct
    where TInner : struct, ISegmentSink, ISegmentStartSink<TStart>
{
    public TInner Inner;
    public readonly List<double> StartLoss;
    private double _loss;

    public InterfaceEventSink(TInner inner) { Inner = inner; StartLoss = new List<double>(); _loss = 0; }

    public void SegmentStart(in TStart start, int steps)
    {
        Inner.SegmentStart(in start, steps);
        if (start is RayState3 s) _loss = s.InterfaceLoss;
    }

    public bool Accept(in RaySeg segment)
    {
        StartLoss.Add(_loss);
        return Inner.Accept(in segment);
    }

    /// <summary>The events among <paramref name="segments"/> (the chain the inner sink kept), with <paramref name="finalLoss"/> after the last.</summary>
    public readonly List<TraceInterfaceEvent> Events(IReadOnlyList<RaySeg> segments, double finalLoss)
    {
        var events = new List<TraceInterfaceEvent>();
        for (int i = 0; i < segments.Count && i < StartLoss.Count; i++)
        {
            RaySeg s = segments[i];
            if (s.EndEvent == RendererCore.Optics.InterfaceEvent.None) continue;
            double before = 1 - StartLoss[i], after = 1 - (i + 1 < StartLoss.Count ? StartLoss[i + 1] : finalLoss);
            double followed = before > 0 ? after / before : 1;
            events.Add(new TraceInterfaceEvent(s.EndEvent, i, s.B, s.TraveledB, followed, 1 - followed));
        }
        return events;
    }
}
