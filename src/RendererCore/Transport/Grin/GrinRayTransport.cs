using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>Tier-0 GRIN transport for one field representation and one integrator (a fresh integrator per ray).</summary>
public readonly struct GrinRayTransport<TField, TIntegrator> : IRayTransport<RayState3>, IStraightFlightTransport
    where TField : struct, IIndexJumpField
    where TIntegrator : struct, IIntegrator<GrinState>
{
    private readonly TField _field;
    private readonly TransportSettings _settings;
    private readonly FieldVolumes _volumes;

    public GrinRayTransport(TField field, TransportSettings settings, FieldVolumes volumes)
    {
        _field = field; _settings = settings; _volumes = volumes;
    }

    /// <summary>The field, settings and volumes (for backends that flatten the transport, such as the GPU kernels).</summary>
    public TField Field => _field;
    public TransportSettings Settings => _settings;
    public FieldVolumes Volumes => _volumes;

    public TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink
    {
        TIntegrator integrator = default;
        return GrinTransport.Advance(in _field, ref integrator, start, in _settings, in _volumes, ref sink);
    }

    public TransportResult Advance<TSink, TStarts>(RayState3 start, ref TSink sink, ref TStarts starts)
        where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<RayState3>
    {
        TIntegrator integrator = default;
        return GrinTransport.Advance(in _field, ref integrator, start, in _settings, in _volumes, ref sink, ref starts);
    }

    public bool CanRetrace => true;

    /// <summary>
    /// Straight flight where no field is bound: no field box (the transport never leaves its vacuum branch) and no field
    /// whose edge could be a jump surface on the way.
    /// </summary>
    public bool TryStraightFlight(out StraightFlight flight)
    {
        flight = new StraightFlight(_settings.EscapeRadius);
        return _volumes.Boxes.Length == 0 && _field is FieldSystem { FieldCount: 0 };
    }

    public TransportResult Retrace<TSink>(in RayState3 from, double arcLength, double maxPieceLength, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<RayState3>
    {
        TIntegrator integrator = default;
        return GrinRetrace.Run(in _field, ref integrator, from, arcLength, maxPieceLength, in _settings, in _volumes, ref sink);
    }
}
