using System;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// Pass-2 for one ray, segment by segment in path order: the broadphase/narrowphase test of each segment, with
/// curved-hit refinement on the transport's re-integrated path where the capsule touches a surface (within the
/// SoftGate budgets), until the first hit. The same code serves a chain handed over as it is produced (Core) and a
/// chain buffered for a serial Pass-2 (Legacy), so both give the same hits bit for bit; <c>trace</c> uses it too
/// (through <see cref="RefinedFirstHitSink{TTransport, TStart, TGeometry, TInner}"/>).
/// </summary>
public struct RayHitSearch<TTransport, TStart, TGeometry>
    where TTransport : struct, IRayTransport<TStart>
    where TStart : struct
    where TGeometry : struct, IGeometryQueryProvider
{
    private readonly TTransport _transport;
    private readonly TGeometry _geometry;
    private readonly double _tau;
    private readonly bool _refine, _anyGeometry;
    private readonly int _geometryUniverses;
    private double _traveledA;
    private int _index;

    /// <summary>Refinement budgets left and counts so far (carried from ray to ray along a row).</summary>
    public RefineTally Tally;
    public bool Hit;
    public GeometryHit HitInfo;
    /// <summary>Direction of the chord or sub-chord the hit was found on (orients the shading normal).</summary>
    public Common.Double3 HitDirection;
    /// <summary>Start of that chord or sub-chord (its end is the start plus <see cref="HitDirection"/>).</summary>
    public Common.Double3 HitPieceStart;
    /// <summary>The transport's state at <see cref="HitPieceStart"/> (the segment's start state, or the refined sub-chord's).</summary>
    public TStart HitPieceState;
    public double PathToHit;
    /// <summary>Index of the hit segment in the chain, and the integration steps taken up to its end.</summary>
    public int HitSegment, HitSteps;
    /// <summary>The universe of the hit segment (whose snapshot shades the hit).</summary>
    public int HitUniverse;
    public long Candidates;

    public RayHitSearch(in TTransport transport, in TGeometry geometry, RefinePolicy policy, RefineTally tally)
    {
        _transport = transport; _geometry = geometry; _tau = policy.Tau; _refine = policy.Enabled; _anyGeometry = policy.AnyGeometry; Tally = tally;
        _geometryUniverses = policy.GeometryUniverses; HitUniverse = 0;
        _traveledA = 0; _index = 0;
        Hit = false; HitInfo = default; HitDirection = default; HitPieceStart = default; HitPieceState = default; PathToHit = -1; HitSegment = -1; HitSteps = 0; Candidates = 0;
    }

    /// <summary>
    /// Ready for a new ray with budgets <paramref name="tally"/>: the state a new search over the same transport, geometry
    /// and policy starts in, without copying them again (a row's rays can share one search).
    /// </summary>
    public void Restart(in RefineTally tally)
    {
        Tally = tally; HitUniverse = 0;
        _traveledA = 0; _index = 0;
        Hit = false; HitInfo = default; HitDirection = default; HitPieceStart = default; HitPieceState = default; PathToHit = -1; HitSegment = -1; HitSteps = 0; Candidates = 0;
    }

    /// <summary>Tests the next segment (start state <paramref name="start"/>, <paramref name="steps"/> taken to its end); false once it hit.</summary>
    public bool Offer(in RaySeg seg, in TStart start, int steps)
    {
        int index = _index++;
        double traveledA = _traveledA;
        _traveledA = seg.TraveledB;
        if (!_anyGeometry || seg.Universe >= _geometryUniverses) return true;
        bool found;
        Common.Double3 direction = seg.B - seg.A, pieceStart = seg.A;
        TStart pieceState = start;
        GeometryHit h;
        double pathToHit = -1;
        bool curved = _refine && seg.RadiusBound > _tau && _geometry.CapsuleTouchesSurface(seg);
        if (curved && Tally.RowLeft > 0 && Tally.PixelLeft > 0)
        {
            Tally.RowLeft--; Tally.PixelLeft--; Tally.Refined++;
            found = CurvedHitRefiner<TTransport, TStart, TGeometry>.Refine(_transport, _geometry, _tau, start, seg, traveledA, out var r, _geometryUniverses);
            Tally.SubChords += r.SubChords; Tally.Unresolved += r.Unresolved; Tally.Steps += r.Steps;
            h = r.HitInfo;
            if (found) { pathToHit = r.PathToHit; direction = r.HitPiece.B - r.HitPiece.A; pieceStart = r.HitPiece.A; pieceState = r.HitPieceState; }
        }
        else
        {
            if (curved) Tally.Fallbacks++;
            found = _geometry.ClosestHit(seg, out h, out int candidates);
            Candidates += candidates;
            if (found) pathToHit = traveledA + h.T * (seg.TraveledB - traveledA);
        }
        if (!found) return true;
        Hit = true; HitInfo = h; PathToHit = pathToHit; HitSegment = index; HitSteps = steps; HitUniverse = seg.Universe;
        HitDirection = direction; HitPieceStart = pieceStart; HitPieceState = pieceState;
        return false;
    }
}

/// <summary>Refinement budgets left (a row's, a pixel's) and counts so far (SoftGate, docs/GEOMETRY.md).</summary>
public struct RefineTally
{
    public long RowLeft, PixelLeft, Refined, Fallbacks, Unresolved, SubChords, Steps;
}
