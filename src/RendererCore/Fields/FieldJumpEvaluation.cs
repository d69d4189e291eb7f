using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Where a field table's n jumps: each enabled field is cut off at its support radius ρ = rOuter (ρ = |q| for a
/// SphereRadial field, |q|∞ for a BoxVolume), so wherever its δn is not 0 at that edge n jumps across the surface
/// ρ(q) = rOuter. Surface ids are field indices; the level is ρ(q) − rOuter in the field's local units. The one
/// implementation behind <see cref="FieldSystem"/>'s <see cref="IIndexJumpField"/> members and the GPU kernels'.
/// </summary>
public static class FieldJumpEvaluation
{
    /// <summary>Chord bisection stops when the bracket is this fraction of the chord (about the rounding of the chord parameter).</summary>
    private const double ChordResolution = 1e-15;

    /// <inheritdoc cref="IIndexJumpField.FirstJumpCrossing"/>
    public static bool FirstJumpCrossing<TTable>(in TTable table, Double3 a, Double3 b, out int surface, out double t)
        where TTable : struct, IFieldTable
    {
        surface = -1; t = double.PositiveInfinity;
        int count = table.Count;
        if (count == 0) return false;
        var chord = Aabb3.FromPoints(a, b);
        for (int i = 0; i < count; i++)
        {
            if (!table.WorldBounds(i).Overlaps(chord)) continue;
            double radius = JumpRadius(in table, i);
            if (double.IsNaN(radius)) continue;
            Affine3 localFromWorld = table.LocalFromWorld(i);
            Double3 qa = localFromWorld.TransformPoint(a), qb = localFromWorld.TransformPoint(b);
            bool insideA = Rho(in table, i, qa) < radius;
            if (insideA == Rho(in table, i, qb) < radius) continue;
            // The map to local space is affine, so the chord stays a straight line there: bisect on its parameter.
            double lo = 0, hi = 1;
            while (hi - lo > ChordResolution)
            {
                double mid = 0.5 * (lo + hi);
                if (Rho(in table, i, qa + (qb - qa) * mid) < radius == insideA) lo = mid; else hi = mid;
            }
            double tc = 0.5 * (lo + hi);
            if (tc >= t) continue;
            // A surface where the field's δn is 0 at the edge is no interface (a Luneburg rim, a curve ending at 0).
            Double3 inside = (qa + (qb - qa) * tc) * (1 - 1e-9);
            if (Math.Abs(FieldEvaluation.Contribution(in table, i, table.WorldFromLocal(i).TransformPoint(inside), out _)) <= FieldSystem.JumpThreshold) continue;
            t = tc; surface = i;
        }
        return surface >= 0;
    }

    /// <inheritdoc cref="IIndexJumpField.JumpLevel"/>
    public static double JumpLevel<TTable>(in TTable table, int surface, Double3 p, out Double3 gradient) where TTable : struct, IFieldTable
    {
        Affine3 localFromWorld = table.LocalFromWorld(surface);
        Double3 q = localFromWorld.TransformPoint(p);
        double rho;
        Double3 dRho;
        if (table.Shape(surface) == FieldShapeType.SphereRadial)
        {
            rho = q.Length();
            dRho = rho > 0 ? q / rho : Double3.UnitX;
        }
        else FieldEvaluation.BoxRadius(q, out rho, out dRho);
        gradient = localFromWorld.TransposeTransformVector(dRho);
        return rho - JumpRadius(in table, surface);
    }

    /// <inheritdoc cref="FieldSystem.EdgeJump"/>
    public static double EdgeJump<TTable>(in TTable table, int i) where TTable : struct, IFieldTable
    {
        double radius = JumpRadius(in table, i);
        if (double.IsNaN(radius)) return 0;
        bool sphere = table.Shape(i) == FieldShapeType.SphereRadial;
        Affine3 worldFromLocal = table.WorldFromLocal(i);
        double worst = 0;
        for (int x = -1; x <= 1; x++)
            for (int y = -1; y <= 1; y++)
                for (int z = -1; z <= 1; z++)
                {
                    if (x == 0 && y == 0 && z == 0) continue;
                    var u = new Double3(x, y, z);
                    Double3 q = (sphere ? u.Normalized() : u) * (radius * (1 - 1e-9));
                    worst = Math.Max(worst, Math.Abs(FieldEvaluation.Contribution(in table, i, worldFromLocal.TransformPoint(q), out _)));
                }
        return worst;
    }

    /// <summary>The support radius at which field <paramref name="i"/> may jump, or NaN where its n reaches the edge continuously.</summary>
    internal static double JumpRadius<TTable>(in TTable table, int i) where TTable : struct, IFieldTable
    {
        if ((table.Flags(i) & FieldFlags.Disabled) != 0) return double.NaN;
        int o = table.ParamOffset(i);
        double rOuter = table.Param(o + PackedParamBuffer.ROuter);
        double amplitude = table.Param(o + PackedParamBuffer.Amplitude);
        FieldCurveType curve = table.Curve(i);
        if (curve == FieldCurveType.Expression || curve == FieldCurveType.MaxwellFishEye) return rOuter;
        if (curve >= FieldCurveType.Luneburg)
        {
            // Luneburg and Eaton reach n = 1 at their own radius and contribute nothing beyond it: continuous, unless the
            // support cuts them off first.
            double radius = table.Param(o + PackedParamBuffer.ProfileRadius);
            if (!(radius > 0)) radius = rOuter;
            return radius > rOuter ? rOuter : double.NaN;
        }
        if (amplitude == 0) return double.NaN;
        // A y-slab's value on its side faces is the whole curve, so only a curve that is 0 everywhere is continuous there.
        if (table.Shape(i) == FieldShapeType.BoxVolume && (table.Flags(i) & FieldFlags.SlabY) != 0) return rOuter;
        double edge = FieldCurves.Eval(curve, 1, table.Param(o + PackedParamBuffer.A), table.Param(o + PackedParamBuffer.B),
            table.Param(o + PackedParamBuffer.C), out _);
        return edge == 0 ? double.NaN : rOuter;
    }

    private static double Rho<TTable>(in TTable table, int i, Double3 q) where TTable : struct, IFieldTable =>
        table.Shape(i) == FieldShapeType.SphereRadial ? q.Length() : q.MaxAbsComponent();
}
