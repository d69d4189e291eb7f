using System;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// Curved-segment intersection with a guarantee (docs/GEOMETRY.md): re-integrates a segment's true path from its
/// start state, splits it into pieces whose envelope bound is ≤ τ (recursively bisecting pieces that are still
/// wider), and tests the sub-chords in path order; the first sub-chord hit is the hit. Pieces whose capsule touches
/// no surface are skipped without a chord test. Used as the sink of <see cref="IRayTransport{TStart}.Retrace{TSink}"/>;
/// the same for every tier (<typeparamref name="TStart"/> is the transport's segment start state).
/// </summary>
public struct CurvedHitRefiner<TTransport, TStart, TGeometry> : ISegmentSink, ISegmentStartSink<TStart>
    where TTransport : struct, IRayTransport<TStart>
    where TStart : struct
    where TGeometry : struct, IGeometryQueryProvider
{
    /// <summary>Levels of re-splitting below the first subdivision; a piece still above τ there is tested by its chord and counted.</summary>
    public const int MaxDepth = 7;
    /// <summary>
    /// Pieces per subdivision at most: a hierarchy, so only the pieces whose capsule touches a surface are split
    /// again (8⁸ ≈ 1.7·10⁷ pieces at full depth). Splitting a long, strongly bent segment straight into the ~√(r/τ)
    /// pieces it needs re-integrated all of them even where nothing is near.
    /// </summary>
    public const int MaxPieces = 8;

    private readonly TTransport _transport;
    private readonly TGeometry _geometry;
    private readonly double _tau;
    private readonly int _depth, _geometryUniverses;
    private TStart _pending;
    private double _traveledA;

    public bool Hit;
    public GeometryHit HitInfo;
    /// <summary>Path length from the ray origin to the hit (on the re-integrated path).</summary>
    public double PathToHit;
    /// <summary>The sub-chord the hit was found on.</summary>
    public RaySeg HitPiece;
    /// <summary>The re-integrated state at the start of <see cref="HitPiece"/> (its exact position and tangent).</summary>
    public TStart HitPieceState;
    public long SubChords, Unresolved, Steps;

    /// <summary>A refiner of one piece at <paramref name="depth"/>; pieces in universes 0 … <paramref name="geometryUniverses"/> − 1 are tested (an atlas's universes each have geometry; a lone wormhole's far side has none).</summary>
    public CurvedHitRefiner(TTransport transport, TGeometry geometry, double tau, int depth, double traveledA, int geometryUniverses = 1)
    {
        _transport = transport; _geometry = geometry; _tau = tau; _depth = depth; _traveledA = traveledA; _geometryUniverses = geometryUniverses;
        _pending = default; Hit = false; HitInfo = default; PathToHit = -1; HitPiece = default; HitPieceState = default;
        SubChords = Unresolved = Steps = 0;
    }

    /// <summary>Pieces needed so that a bound of <paramref name="radius"/> (∝ length²) drops to τ: ⌈√(radius/τ)⌉, capped.</summary>
    public static int PiecesFor(double radius, double tau) =>
        (int)Math.Clamp(Math.Ceiling(Math.Sqrt(radius / tau) * (1 + 1e-9)), 2, MaxPieces);

    /// <summary>Refines one chain segment from its start state; true with the hit when the path meets a surface.</summary>
    public static bool Refine(in TTransport transport, in TGeometry geometry, double tau, in TStart start, in RaySeg segment,
        double traveledA, out CurvedHitRefiner<TTransport, TStart, TGeometry> result, int geometryUniverses = 1)
    {
        result = new CurvedHitRefiner<TTransport, TStart, TGeometry>(transport, geometry, tau, 0, traveledA, geometryUniverses);
        double length = segment.TraveledB - traveledA;
        TransportResult r = transport.Retrace(in start, length, length / PiecesFor(segment.RadiusBound, tau), ref result);
        result.Steps += r.Steps;
        return result.Hit;
    }

    public void SegmentStart(in TStart start, int steps) => _pending = start;

    public bool Accept(in RaySeg piece)
    {
        double length = piece.TraveledB - _traveledA;
        if (piece.Universe >= _geometryUniverses)
        {
            // Past a lone wormhole's throat: the scene's geometry is not there.
            _traveledA = piece.TraveledB;
            return true;
        }
        if (piece.RadiusBound > _tau && _geometry.CapsuleTouchesSurface(piece))
        {
            if (_depth < MaxDepth)
            {
                var child = new CurvedHitRefiner<TTransport, TStart, TGeometry>(_transport, _geometry, _tau, _depth + 1, _traveledA, _geometryUniverses);
                TransportResult r = _transport.Retrace(in _pending, length, length / PiecesFor(piece.RadiusBound, _tau), ref child);
                SubChords += child.SubChords; Unresolved += child.Unresolved; Steps += child.Steps + r.Steps;
                if (child.Hit)
                {
                    Hit = true; HitInfo = child.HitInfo; PathToHit = child.PathToHit; HitPiece = child.HitPiece; HitPieceState = child.HitPieceState;
                    return false;
                }
                _traveledA = piece.TraveledB;
                return true;
            }
            Unresolved++;
        }
        else if (piece.RadiusBound > _tau)
        {
            // The capsule touches nothing, so neither the path nor the chord can meet a surface here.
            _traveledA = piece.TraveledB;
            return true;
        }
        SubChords++;
        if (_geometry.ClosestHit(piece, out GeometryHit h, out _))
        {
            Hit = true; HitInfo = h; HitPiece = piece; HitPieceState = _pending;
            PathToHit = _traveledA + h.T * length;
            return false;
        }
        _traveledA = piece.TraveledB;
        return true;
    }
}
