using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// The CPU's <see cref="ICurvedMedium"/>: velocity, media boxes and placement behind one reference. Transports call several
/// metric members per step on a readonly field of the metric's (generic) type, which C# copies for each call, so the
/// metric holding this is kept small.
/// </summary>
public readonly struct CurvedMedium : ICurvedMedium
{
    private readonly Parts _parts;

    private sealed class Parts(MediumVelocityField velocity, CurvedMediaSupport media, MetricPlacement placement)
    {
        public readonly MediumVelocityField Velocity = velocity;
        public readonly CurvedMediaSupport Media = media;
        public readonly MetricPlacement Placement = placement;
    }

    /// <param name="velocity">The medium's v(x) in scene coordinates (|v| &lt; 1).</param>
    /// <param name="media">Scene boxes outside which n ≡ 1.</param>
    /// <param name="sceneFromChart">Rigid map from chart (x¹, x², x³) to scene coordinates (the metric's placement).</param>
    /// <exception cref="System.ArgumentException"><paramref name="sceneFromChart"/> is not a rotation plus translation.</exception>
    public CurvedMedium(MediumVelocityField velocity, CurvedMediaSupport media, Affine3 sceneFromChart) =>
        _parts = new Parts(velocity, media, new MetricPlacement(sceneFromChart));

    public MediumVelocityField Velocity => _parts.Velocity;
    public CurvedMediaSupport Media => _parts.Media;
    public MetricPlacement Placement => _parts.Placement;

    public bool IsPlaced => _parts.Placement.IsPlaced;
    public Double3 PointToScene(Double3 p) => _parts.Placement.PointToScene(p);
    public Double3 VectorToScene(Double3 v) => _parts.Placement.VectorToScene(v);
    public Double3 VectorToMetric(Double3 v) => _parts.Placement.VectorToMetric(v);
    public bool Contains(Double3 p) => _parts.Media.Contains(p);
    public double EntryDistance(Double3 p, Double3 d) => _parts.Media.EntryDistance(p, d);
    public Double3 At(Double3 p, out VelocityGradient jacobian) => _parts.Velocity.At(p, out jacobian);
}

/// <summary>
/// <see cref="ICurvedMedium"/> over flat stores (device buffers in a GPU kernel): the media boxes with their union, the
/// velocity regions and the placement by value, answering exactly as <see cref="CurvedMedium"/> does for the same data.
/// </summary>
public readonly struct FlatCurvedMedium<TBoxes, TRegions> : ICurvedMedium
    where TBoxes : struct, IValueList<Aabb3> where TRegions : struct, IValueList<FlatVelocityRegion>
{
    private readonly MetricPlacement _placement;
    private readonly Aabb3 _union;
    private readonly TBoxes _boxes;
    private readonly FlatVelocityField<TRegions> _velocity;

    public FlatCurvedMedium(MetricPlacement placement, Aabb3 union, TBoxes boxes, TRegions regions)
    {
        _placement = placement; _union = union; _boxes = boxes; _velocity = new FlatVelocityField<TRegions>(regions);
    }

    public bool IsPlaced => _placement.IsPlaced;
    public Double3 PointToScene(Double3 p) => _placement.PointToScene(p);
    public Double3 VectorToScene(Double3 v) => _placement.VectorToScene(v);
    public Double3 VectorToMetric(Double3 v) => _placement.VectorToMetric(v);
    public bool Contains(Double3 p) => CurvedMediaSupport.Contains(_union, _boxes, p);
    public double EntryDistance(Double3 p, Double3 d) => Transport.FieldBoxQueries.EntryDistance(in _boxes, p, d);
    public Double3 At(Double3 p, out VelocityGradient jacobian) => _velocity.At(p, out jacobian);
}
