using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// Where one mouth of a wormhole sits in one universe: the universe's index, a rotation and translation from the mouth's
/// own frame (centre at its origin) to that universe's coordinates, and a uniform scale (world length per chart length).
/// Null rays do not see a constant conformal factor, so the two mouths of one wormhole may have different scales (the
/// universes' units differ); the throat is the same sphere in the chart.
/// </summary>
public readonly struct MouthPlacement
{
    public readonly int Universe;
    public readonly double Scale;
    private readonly Affine3 _worldFromMouth, _mouthFromWorld;

    /// <exception cref="ArgumentException">The transform is not a rotation and a translation, or the scale is not a finite number &gt; 0, or the universe is negative.</exception>
    public MouthPlacement(int universe, Affine3 worldFromMouth, double scale = 1)
    {
        if (universe < 0) throw new ArgumentException($"a mouth's universe index must be ≥ 0 (got {universe})", nameof(universe));
        if (!(scale > 0) || !double.IsFinite(scale)) throw new ArgumentException($"a mouth's scale must be a finite number > 0 (got {scale})", nameof(scale));
        if (!MetricPlacement.IsRigid(in worldFromMouth))
            throw new ArgumentException("a mouth's placement must be a rotation and a translation (put its size in the scale; no shear or mirror)", nameof(worldFromMouth));
        Universe = universe; Scale = scale;
        _worldFromMouth = worldFromMouth;
        _mouthFromWorld = worldFromMouth.Inverse();
    }

    private MouthPlacement(int universe, double scale, in Affine3 worldFromMouth, in Affine3 mouthFromWorld)
    {
        Universe = universe; Scale = scale; _worldFromMouth = worldFromMouth; _mouthFromWorld = mouthFromWorld;
    }

    /// <summary>
    /// The same mouth with its frame turned by the rotation <paramref name="mouthFromTurned"/> (columns: the turned axes in the
    /// mouth's frame). A spherically symmetric wormhole looks the same in any frame, so turning both mouths alike changes nothing
    /// physical; the atlas turns each visit's frame so the ray moves in its equator, far from the chart's poles.
    /// </summary>
    public MouthPlacement Turned(in Affine3 mouthFromTurned)
    {
        Affine3 turnedFromMouth = new(mouthFromTurned.M00, mouthFromTurned.M10, mouthFromTurned.M20, mouthFromTurned.M01, mouthFromTurned.M11,
            mouthFromTurned.M21, mouthFromTurned.M02, mouthFromTurned.M12, mouthFromTurned.M22, default);
        return new MouthPlacement(Universe, Scale, _worldFromMouth.Compose(in mouthFromTurned), turnedFromMouth.Compose(in _mouthFromWorld));
    }

    /// <summary>A mouth at <paramref name="centre"/> with the universe's axes.</summary>
    public static MouthPlacement At(int universe, Double3 centre, double scale = 1) => new(universe, Affine3.Translation(centre), scale);

    public Double3 Centre => _worldFromMouth.T;
    public Affine3 WorldFromMouth => _worldFromMouth;

    /// <summary>World point of a point of the mouth's chart frame (chart lengths).</summary>
    public Double3 PointToWorld(Double3 local) => _worldFromMouth.TransformPoint(local * Scale);
    public Double3 PointToLocal(Double3 world) => _mouthFromWorld.TransformPoint(world) / Scale;
    /// <summary>Directions rotate only (unit stays unit).</summary>
    public Double3 DirectionToWorld(Double3 local) => _worldFromMouth.TransformVector(local);
    public Double3 DirectionToLocal(Double3 world) => _mouthFromWorld.TransformVector(world);
}
