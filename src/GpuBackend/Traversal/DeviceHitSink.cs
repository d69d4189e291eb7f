using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Traversal;

/// <summary>What a device Pass-2 found for one ray (blittable: flags are bytes).</summary>
public struct DeviceHit<TStart> where TStart : unmanaged
{
    /// <summary>1 when a chord hit was found.</summary>
    public byte Hit;
    /// <summary>
    /// 1 when the ray reached a segment the CPU would refine (curved-hit refinement: the capsule touches a surface and the
    /// segment bends more than τ): the device stopped there and the ray belongs to the host's Pass-2.
    /// </summary>
    public byte NeedsHost;
    public GeometryHit HitInfo;
    /// <summary>The hit chord's direction and start, and the transport's state at its start (as <see cref="RayHitSearch{TTransport, TStart, TGeometry}"/> reports them).</summary>
    public Double3 HitDirection, HitPieceStart;
    public TStart HitPieceState;
    public double PathToHit;
    public int HitSegment, HitSteps, HitUniverse;
    /// <summary>Broadphase candidates over the ray's tested segments.</summary>
    public long Candidates;

    /// <summary>The host's form of the search's outcome (for a ray the device kept: <see cref="NeedsHost"/> 0).</summary>
    public readonly SearchedHit ToSearchedHit() => new()
    {
        Hit = Hit != 0, HitInfo = HitInfo, HitDirection = HitDirection, HitPieceStart = HitPieceStart, PathToHit = PathToHit,
        HitSegment = HitSegment, HitSteps = HitSteps, HitUniverse = HitUniverse, Candidates = Candidates,
        HitPieceRay = typeof(TStart) == typeof(RayState3) ? System.Runtime.CompilerServices.Unsafe.As<TStart, RayState3>(ref System.Runtime.CompilerServices.Unsafe.AsRef(in HitPieceState)) : default,
    };
}

/// <summary>
/// Pass-2 on the device as a segment sink, fed as the transport produces each segment: <see cref="RayHitSearch{TTransport, TStart, TGeometry}"/>'s
/// chord branch over <see cref="DeviceGeometryQuery"/> (same segment order, same skipped universes, same path-to-hit), stopping the
/// ray at its first hit, at the per-ray segment cap (as the CPU's recorder) or at the first segment the CPU would refine, which
/// it hands to the host (<see cref="DeviceHit{TStart}.NeedsHost"/>): curved-hit refinement re-integrates recursively, which
/// kernels cannot. Rays that need no refinement never spend refinement budget on the CPU either, so a ray's device answer
/// is the CPU's and the host's share of rays sees the budgets the CPU would.
/// </summary>
public struct DeviceHitSink<TStart> : ISegmentSink, ISegmentStartSink<TStart> where TStart : unmanaged
{
    private readonly DeviceGeometry _geometry;
    private readonly double _tau;
    private readonly bool _refine, _anyGeometry;
    private readonly int _geometryUniverses, _cap;
    private double _traveledA, _pathToHit;
    private int _index, _count, _pendingSteps, _hitSegment, _hitSteps, _hitUniverse;
    private bool _hit, _needsHost;
    private long _candidates;
    private TStart _pending, _hitState;
    private GeometryHit _hitInfo;
    private Double3 _hitDirection, _hitPieceStart;

    public DeviceHitSink(in DeviceGeometry geometry, DeviceRefinePolicy policy, int maxSegmentsPerRay)
    {
        _geometry = geometry; _tau = policy.Tau; _refine = policy.Refine != 0; _anyGeometry = policy.AnyGeometry != 0;
        _geometryUniverses = policy.GeometryUniverses; _cap = maxSegmentsPerRay;
        _traveledA = 0; _pathToHit = -1; _index = 0; _count = 0; _pendingSteps = 0; _hitSegment = -1; _hitSteps = 0; _hitUniverse = 0;
        _hit = false; _needsHost = false; _candidates = 0; _pending = default; _hitState = default; _hitInfo = default;
        _hitDirection = default; _hitPieceStart = default;
    }

    /// <summary>The ray's Pass-2 outcome so far (final once the transport has returned).</summary>
    public readonly DeviceHit<TStart> Result => new()
    {
        Hit = _hit ? (byte)1 : (byte)0, NeedsHost = _needsHost ? (byte)1 : (byte)0, HitInfo = _hitInfo,
        HitDirection = _hitDirection, HitPieceStart = _hitPieceStart, HitPieceState = _hitState,
        PathToHit = _pathToHit, HitSegment = _hitSegment, HitSteps = _hitSteps, HitUniverse = _hitUniverse, Candidates = _candidates,
    };

    public void SegmentStart(in TStart start, int steps) { _pending = start; _pendingSteps = steps; }

    public bool Accept(in RaySeg seg)
    {
        if (!Offer(in seg)) return false;
        return ++_count < _cap; // the CPU recorder's cap: the segment that reaches it is the last
    }

    private bool Offer(in RaySeg seg)
    {
        int index = _index++;
        double traveledA = _traveledA;
        _traveledA = seg.TraveledB;
        if (!_anyGeometry || seg.Universe >= _geometryUniverses) return true;
        if (_refine && seg.RadiusBound > _tau && DeviceGeometryQuery.CapsuleTouchesSurface(in _geometry, in seg))
        {
            _needsHost = true;
            return false;
        }
        bool found = DeviceGeometryQuery.ClosestHit(in _geometry, in seg, out GeometryHit h, out int candidates);
        _candidates += candidates;
        if (!found) return true;
        _hit = true;
        _hitInfo = h;
        _pathToHit = traveledA + h.T * (seg.TraveledB - traveledA);
        _hitSegment = index;
        _hitSteps = _pendingSteps;
        _hitUniverse = seg.Universe;
        _hitDirection = seg.B - seg.A;
        _hitPieceStart = seg.A;
        _hitState = _pending;
        return false;
    }
}
