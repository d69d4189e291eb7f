using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Where the snapshot's n jumps: each enabled field is cut off at its support radius ρ = rOuter (ρ = |q| for a
/// SphereRadial field, |q|∞ for a BoxVolume), so wherever its δn is not 0 at that edge n jumps across the surface
/// ρ(q) = rOuter. Surface ids are field indices; the level is ρ(q) − rOuter in the field's local units.
/// </summary>
public readonly partial struct FieldSystem
{
    /// <summary>
    /// Jumps of |δn| at most this are passed through as if n were continuous: the ray's direction changes by less than
    /// about this many radians (away from grazing) and the Fresnel reflectance is below its square.
    /// </summary>
    public const double JumpThreshold = 1e-12;

    /// <summary>Chord bisection stops when the bracket is this fraction of the chord (about the rounding of the chord parameter).</summary>
    private const double ChordResolution = 1e-15;

    /// <inheritdoc />
    public bool FirstJumpCrossing(Double3 a, Double3 b, out int surface, out double t)
    {
        surface = -1; t = double.PositiveInfinity;
        int count = _fields.Count;
        if (count == 0) return false;
        var chord = Aabb3.FromPoints(a, b);
        for (int i = 0; i < count; i++)
        {
            if (!_fields.WorldBounds[i].Overlaps(chord)) continue;
            double radius = JumpRadius(i);
            if (double.IsNaN(radius)) continue;
            Affine3 localFromWorld = _fields.LocalFromWorld[i];
            Double3 qa = localFromWorld.TransformPoint(a), qb = localFromWorld.TransformPoint(b);
            bool insideA = Rho(i, qa) < radius;
            if (insideA == Rho(i, qb) < radius) continue;
            // The map to local space is affine, so the chord stays a straight line there: bisect on its parameter.
            double lo = 0, hi = 1;
            while (hi - lo > ChordResolution)
            {
                double mid = 0.5 * (lo + hi);
                if (Rho(i, qa + (qb - qa) * mid) < radius == insideA) lo = mid; else hi = mid;
            }
            double tc = 0.5 * (lo + hi);
            if (tc >= t) continue;
            // A surface where the field's δn is 0 at the edge is no interface (a Luneburg rim, a curve ending at 0).
            Double3 inside = (qa + (qb - qa) * tc) * (1 - 1e-9);
            if (Math.Abs(Contribution(i, _fields.WorldFromLocal[i].TransformPoint(inside), out _)) <= JumpThreshold) continue;
            t = tc; surface = i;
        }
        return surface >= 0;
    }

    /// <inheritdoc />
    public double JumpLevel(int surface, Double3 p, out Double3 gradient)
    {
        Affine3 localFromWorld = _fields.LocalFromWorld[surface];
        Double3 q = localFromWorld.TransformPoint(p);
        double rho;
        Double3 dRho;
        if (_fields.Shape[surface] == FieldShapeType.SphereRadial)
        {
            rho = q.Length();
            dRho = rho > 0 ? q / rho : Double3.UnitX;
        }
        else BoxRadius(q, out rho, out dRho);
        gradient = localFromWorld.TransposeTransformVector(dRho);
        return rho - JumpRadius(surface);
    }

    /// <summary>
    /// The largest |δn| of field <paramref name="i"/> just inside its support's edge, sampled at the 26 directions of
    /// the cube's faces, edges and corners (exact for the radial curves, whose value is the same all along the edge; a
    /// sample for Expression fields and y-slabs); 0 where n reaches the edge continuously.
    /// </summary>
    public double EdgeJump(int i)
    {
        double radius = JumpRadius(i);
        if (double.IsNaN(radius)) return 0;
        bool sphere = _fields.Shape[i] == FieldShapeType.SphereRadial;
        double worst = 0;
        for (int x = -1; x <= 1; x++)
            for (int y = -1; y <= 1; y++)
                for (int z = -1; z <= 1; z++)
                {
                    if (x == 0 && y == 0 && z == 0) continue;
                    var u = new Double3(x, y, z);
                    Double3 q = (sphere ? u.Normalized() : u) * (radius * (1 - 1e-9));
                    worst = Math.Max(worst, Math.Abs(Contribution(i, _fields.WorldFromLocal[i].TransformPoint(q), out _)));
                }
        return worst;
    }

    /// <summary>The support radius at which field <paramref name="i"/> may jump, or NaN where its n reaches the edge continuously.</summary>
    private double JumpRadius(int i)
    {
        if ((_fields.Flags[i] & FieldFlags.Disabled) != 0) return double.NaN;
        int o = _fields.ParamOffset[i];
        double rOuter = _params[o + PackedParamBuffer.ROuter];
        double amplitude = _params[o + PackedParamBuffer.Amplitude];
        FieldCurveType curve = _fields.Curve[i];
        if (curve == FieldCurveType.Expression || curve == FieldCurveType.MaxwellFishEye) return rOuter;
        if (curve >= FieldCurveType.Luneburg)
        {
            // Luneburg and Eaton reach n = 1 at their own radius and contribute nothing beyond it: continuous, unless the
            // support cuts them off first.
            double radius = _params[o + PackedParamBuffer.ProfileRadius];
            if (!(radius > 0)) radius = rOuter;
            return radius > rOuter ? rOuter : double.NaN;
        }
        if (amplitude == 0) return double.NaN;
        // A y-slab's value on its side faces is the whole curve, so only a curve that is 0 everywhere is continuous there.
        if (_fields.Shape[i] == FieldShapeType.BoxVolume && (_fields.Flags[i] & FieldFlags.SlabY) != 0) return rOuter;
        double edge = FieldCurves.Eval(curve, 1, _params[o + PackedParamBuffer.A], _params[o + PackedParamBuffer.B],
            _params[o + PackedParamBuffer.C], out _);
        return edge == 0 ? double.NaN : rOuter;
    }

    private double Rho(int i, Double3 q) => _fields.Shape[i] == FieldShapeType.SphereRadial ? q.Length() : q.MaxAbsComponent();
}
