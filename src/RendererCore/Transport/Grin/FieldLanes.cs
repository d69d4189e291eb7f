using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// <see cref="FieldSystem.IndexAt"/> for several points at once, one per lane, for the fields it can take: at most
/// <see cref="MaxFields"/> enabled SphereRadial fields (the count below which <see cref="FieldSystem"/> sums every field
/// in order, with no candidate tree) with a lens profile (Luneburg, Maxwell fish-eye, Eaton) or a Linear, Polynomial,
/// Power or Exponential curve (the last two evaluated lane by lane by <see cref="FieldCurves.Eval"/>, for Math.Pow's and
/// Math.Exp's bits). Each field's contribution is computed in every lane and added only where the scalar code adds it (the point
/// in the field's box, inside its support and profile radius); adding 0 leaves n and ∇n unchanged bit for bit (neither
/// sum can be −0: both start at +0 or 1 and IEEE sums that cancel give +0), so every lane gets the scalar sum's bits.
/// Operations are <see cref="FieldEvaluation.Contribution{TTable}"/>'s and <see cref="LensProfiles.TryEval"/>'s in their
/// order.
/// </summary>
public readonly struct FieldLanes
{
    /// <summary>The most fields a lane field takes (<see cref="FieldSystem"/> prunes candidates by a tree above 4).</summary>
    public const int MaxFields = 4;

    private readonly FieldLaneRecord _f0, _f1, _f2, _f3;
    private readonly int _count;

    /// <summary>
    /// Whether any field may jump at its edge (<see cref="FieldJumpEvaluation.JumpRadius{TTable}"/> not NaN); where none
    /// can, <see cref="FieldSystem.FirstJumpCrossing"/> is false for every chord and the transport need not ask it.
    /// </summary>
    public bool CanJump { get; }

    private FieldLanes(ReadOnlySpan<FieldLaneRecord> fields, bool canJump)
    {
        CanJump = canJump;
        _count = fields.Length;
        _f0 = _count > 0 ? fields[0] : default; _f1 = _count > 1 ? fields[1] : default;
        _f2 = _count > 2 ? fields[2] : default; _f3 = _count > 3 ? fields[3] : default;
    }

    /// <summary>Fields in the lane form.</summary>
    public int Count => _count;

    /// <summary>
    /// The lane form of <paramref name="system"/>; false (with <paramref name="reason"/>) where a field is of a kind it
    /// does not take, or there are more than <see cref="MaxFields"/> fields.
    /// </summary>
    public static bool TryCreate(in FieldSystem system, out FieldLanes lanes, out string reason)
    {
        lanes = default;
        SnapshotFieldTable table = system.Table;
        if (table.Count > MaxFields) { reason = $"{table.Count} fields (lanes take at most {MaxFields})"; return false; }
        Span<FieldLaneRecord> records = stackalloc FieldLaneRecord[MaxFields];
        int n = 0;
        bool canJump = false;
        for (int i = 0; i < table.Count; i++)
        {
            canJump |= !double.IsNaN(FieldJumpEvaluation.JumpRadius(in table, i));
            if ((table.Flags(i) & FieldFlags.Disabled) != 0) continue; // contributes 0: skipping it keeps the sums' bits
            if (table.Shape(i) != FieldShapeType.SphereRadial) { reason = $"field {i} is a {table.Shape(i)} (lanes take SphereRadial fields)"; return false; }
            FieldCurveType curve = table.Curve(i);
            if (curve == FieldCurveType.Expression)
            {
                reason = $"field {i} has an Expression profile (lanes take the named lens profiles and the Linear, Polynomial, Power and Exponential curves)";
                return false;
            }
            records[n++] = FieldLaneRecord.Of(in table, i);
        }
        lanes = new FieldLanes(records[..n], canJump);
        reason = "";
        return true;
    }

    /// <summary>n and ∇n at every lane's point (<paramref name="x"/>, <paramref name="y"/>, <paramref name="z"/>).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void IndexAt<T>(T x, T y, T z, out T n, out T gx, out T gy, out T gz) where T : struct, IDoubleLanes<T>
    {
        n = T.Broadcast(1); gx = T.Broadcast(0); gy = gx; gz = gx;
        if (_count > 0) Add(in _f0, x, y, z, ref n, ref gx, ref gy, ref gz);
        if (_count > 1) Add(in _f1, x, y, z, ref n, ref gx, ref gy, ref gz);
        if (_count > 2) Add(in _f2, x, y, z, ref n, ref gx, ref gy, ref gz);
        if (_count > 3) Add(in _f3, x, y, z, ref n, ref gx, ref gy, ref gz);
    }

    /// <summary>
    /// All bits set in the lanes whose chord from a to b may cross a jump surface: some field that can jump has one end
    /// inside its jump radius and the other not, by <see cref="FieldJumpEvaluation.FirstJumpCrossing{TTable}"/>'s own
    /// test (the local radius of each end, in its operations). Where the mask is clear that method finds no crossing, so
    /// the transport skips it.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public T MayCrossJump<T>(T ax, T ay, T az, T bx, T by, T bz) where T : struct, IDoubleLanes<T>
    {
        T any = T.Broadcast(0);
        if (_count > 0 && _f0.CanJump) any = LaneMasks.Or(any, SidesDiffer(in _f0, ax, ay, az, bx, by, bz));
        if (_count > 1 && _f1.CanJump) any = LaneMasks.Or(any, SidesDiffer(in _f1, ax, ay, az, bx, by, bz));
        if (_count > 2 && _f2.CanJump) any = LaneMasks.Or(any, SidesDiffer(in _f2, ax, ay, az, bx, by, bz));
        if (_count > 3 && _f3.CanJump) any = LaneMasks.Or(any, SidesDiffer(in _f3, ax, ay, az, bx, by, bz));
        return any;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T SidesDiffer<T>(in FieldLaneRecord f, T ax, T ay, T az, T bx, T by, T bz) where T : struct, IDoubleLanes<T>
    {
        T radius = T.Broadcast(f.JumpRadius);
        T a = LaneMasks.LessThan(LocalRadius(in f, ax, ay, az), radius), b = LaneMasks.LessThan(LocalRadius(in f, bx, by, bz), radius);
        return LaneMasks.Or(LaneMasks.And(a, LaneMasks.Not(b)), LaneMasks.And(LaneMasks.Not(a), b));
    }

    /// <summary>|L·p| (a SphereRadial field's ρ), as TransformPoint and Length compute it.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T LocalRadius<T>(in FieldLaneRecord f, T x, T y, T z) where T : struct, IDoubleLanes<T>
    {
        Affine3 m = f.LocalFromWorld;
        T qx = T.Broadcast(m.M00) * x + T.Broadcast(m.M01) * y + T.Broadcast(m.M02) * z + T.Broadcast(m.T.X);
        T qy = T.Broadcast(m.M10) * x + T.Broadcast(m.M11) * y + T.Broadcast(m.M12) * z + T.Broadcast(m.T.Y);
        T qz = T.Broadcast(m.M20) * x + T.Broadcast(m.M21) * y + T.Broadcast(m.M22) * z + T.Broadcast(m.T.Z);
        return T.Sqrt(qx * qx + qy * qy + qz * qz);
    }

    /// <summary>One field's δn and world gradient added where the scalar sum adds them.</summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private static void Add<T>(in FieldLaneRecord f, T x, T y, T z, ref T n, ref T gx, ref T gy, ref T gz) where T : struct, IDoubleLanes<T>
    {
        Affine3 m = f.LocalFromWorld;
        T mask = LaneMasks.And(LaneMasks.And(LaneMasks.And(LaneMasks.LessOrEqual(T.Broadcast(f.Bounds.Min.X), x), LaneMasks.LessOrEqual(x, T.Broadcast(f.Bounds.Max.X))),
                LaneMasks.And(LaneMasks.LessOrEqual(T.Broadcast(f.Bounds.Min.Y), y), LaneMasks.LessOrEqual(y, T.Broadcast(f.Bounds.Max.Y)))),
            LaneMasks.And(LaneMasks.LessOrEqual(T.Broadcast(f.Bounds.Min.Z), z), LaneMasks.LessOrEqual(z, T.Broadcast(f.Bounds.Max.Z))));
        // q = L·p: TransformVector(p) + T.
        T qx = T.Broadcast(m.M00) * x + T.Broadcast(m.M01) * y + T.Broadcast(m.M02) * z + T.Broadcast(m.T.X);
        T qy = T.Broadcast(m.M10) * x + T.Broadcast(m.M11) * y + T.Broadcast(m.M12) * z + T.Broadcast(m.T.Y);
        T qz = T.Broadcast(m.M20) * x + T.Broadcast(m.M21) * y + T.Broadcast(m.M22) * z + T.Broadcast(m.T.Z);
        T rho = T.Sqrt(qx * qx + qy * qy + qz * qz);
        T zero = T.Broadcast(0);
        mask = LaneMasks.And(mask, LaneMasks.Not(LaneMasks.LessThan(T.Broadcast(f.ROuter), rho)));
        // dρ/dq = q/ρ (Double3's division multiplies by 1/ρ), 0 at the centre.
        T inv = T.Broadcast(1.0) / rho, positive = LaneMasks.LessThan(zero, rho);
        T rx = LaneMasks.Select(positive, qx * inv, zero), ry = LaneMasks.Select(positive, qy * inv, zero), rz = LaneMasks.Select(positive, qz * inv, zero);
        T dn, slope;
        switch (f.Curve)
        {
            case FieldCurveType.Luneburg:
            {
                mask = LaneMasks.And(mask, LaneMasks.Not(LaneMasks.LessThan(T.Broadcast(f.Radius), rho)));
                T u = rho / T.Broadcast(f.Radius);
                T index = T.Sqrt(T.MaxOrNaN(T.Broadcast(2) - u * u, T.Broadcast(1e-300)));
                slope = -u / (index * T.Broadcast(f.Radius));
                dn = index - T.Broadcast(1);
                break;
            }
            case FieldCurveType.MaxwellFishEye:
            {
                T u = rho / T.Broadcast(f.Radius);
                T d = T.Broadcast(1) + u * u;
                T index = T.Broadcast(f.Amplitude) / d;
                slope = T.Broadcast(-2 * f.Amplitude) * u / (d * d * T.Broadcast(f.Radius));
                dn = index - T.Broadcast(1);
                break;
            }
            case FieldCurveType.Eaton:
            {
                mask = LaneMasks.And(mask, LaneMasks.Not(LaneMasks.LessThan(T.Broadcast(f.Radius), rho)));
                T u = rho / T.Broadcast(f.Radius), core = T.Broadcast(LensProfiles.EatonCoreFraction);
                T inCore = LaneMasks.LessThan(u, core);
                T uc = LaneMasks.Select(inCore, core, u);
                T index = T.Sqrt(T.MaxOrNaN(T.Broadcast(2) / uc - T.Broadcast(1), zero));
                T flat = LaneMasks.Or(inCore, LaneMasks.Equal(index, zero));
                slope = LaneMasks.Select(flat, zero, T.Broadcast(-1) / (uc * uc * index * T.Broadcast(f.Radius)));
                dn = index - T.Broadcast(1);
                break;
            }
            default:
            {
                // A curve over u = (ρ − rInner)/(rOuter − rInner), clamped at 0 (with no slope) inside rInner.
                T u = (rho - T.Broadcast(f.RInner)) / T.Broadcast(f.Span);
                T below = LaneMasks.LessOrEqual(u, zero);
                u = LaneMasks.Select(below, zero, u);
                T dudrho = LaneMasks.Select(below, zero, T.Broadcast(1 / f.Span));
                T a = T.Broadcast(f.A), b = T.Broadcast(f.B);
                T value, dfdu;
                if (f.Curve == FieldCurveType.Linear) { dfdu = b; value = a + b * u; }
                else if (f.Curve != FieldCurveType.Polynomial) { dfdu = default; value = default; }
                else
                {
                    T c = T.Broadcast(f.C);
                    dfdu = b + T.Broadcast(2 * f.C) * u;
                    value = a + b * u + c * u * u;
                }
                if (f.Curve is FieldCurveType.Power or FieldCurveType.Exponential)
                {
                    // Math.Pow and Math.Exp have no lane form with their bits: FieldCurves.Eval itself, lane by lane.
                    for (int lane = 0; lane < T.Count; lane++)
                    {
                        value[lane] = FieldCurves.Eval(f.Curve, u[lane], f.A, f.B, f.C, out double slopeU);
                        dfdu[lane] = slopeU;
                    }
                }
                T amplitude = T.Broadcast(f.Amplitude);
                dn = amplitude * value;
                slope = amplitude * dfdu * dudrho;
                break;
            }
        }
        T gqx = rx * slope, gqy = ry * slope, gqz = rz * slope;
        if (f.Gordon) { dn = -dn; gqx = -gqx; gqy = -gqy; gqz = -gqz; }
        // ∇ₚ = Lᵀ ∇_q (TransposeTransformVector).
        T wx = T.Broadcast(m.M00) * gqx + T.Broadcast(m.M10) * gqy + T.Broadcast(m.M20) * gqz;
        T wy = T.Broadcast(m.M01) * gqx + T.Broadcast(m.M11) * gqy + T.Broadcast(m.M21) * gqz;
        T wz = T.Broadcast(m.M02) * gqx + T.Broadcast(m.M12) * gqy + T.Broadcast(m.M22) * gqz;
        n += LaneMasks.Select(mask, dn, zero);
        gx += LaneMasks.Select(mask, wx, zero);
        gy += LaneMasks.Select(mask, wy, zero);
        gz += LaneMasks.Select(mask, wz, zero);
    }
}

/// <summary>One field of <see cref="FieldLanes"/>: its box, map and parameters widened from the packed floats as the scalar code reads them.</summary>
internal readonly struct FieldLaneRecord
{
    public readonly Aabb3 Bounds;
    public readonly Affine3 LocalFromWorld;
    public readonly FieldCurveType Curve;
    public readonly bool Gordon;
    public readonly double RInner, ROuter, Amplitude, A, B, C, Radius, Span;
    /// <summary>The radius where the field's n may jump (<see cref="FieldJumpEvaluation.JumpRadius{TTable}"/>; NaN: nowhere).</summary>
    public readonly double JumpRadius;
    public bool CanJump => !double.IsNaN(JumpRadius);

    private FieldLaneRecord(Aabb3 bounds, Affine3 localFromWorld, FieldCurveType curve, bool gordon, double rInner, double rOuter, double amplitude,
        double a, double b, double c, double radius, double jumpRadius)
    {
        JumpRadius = jumpRadius;
        Bounds = bounds; LocalFromWorld = localFromWorld; Curve = curve; Gordon = gordon;
        RInner = rInner; ROuter = rOuter; Amplitude = amplitude; A = a; B = b; C = c; Radius = radius; Span = rOuter - rInner;
    }

    public static FieldLaneRecord Of(in SnapshotFieldTable table, int i)
    {
        int o = table.ParamOffset(i);
        double rOuter = table.Param(o + PackedParamBuffer.ROuter), radius = table.Param(o + PackedParamBuffer.ProfileRadius);
        if (!(radius > 0)) radius = rOuter;
        return new FieldLaneRecord(table.WorldBounds(i), table.LocalFromWorld(i), table.Curve(i), table.Model(i) == MetricModel.GordonMetric,
            table.Param(o + PackedParamBuffer.RInner), rOuter, table.Param(o + PackedParamBuffer.Amplitude), table.Param(o + PackedParamBuffer.A),
            table.Param(o + PackedParamBuffer.B), table.Param(o + PackedParamBuffer.C), radius, FieldJumpEvaluation.JumpRadius(in table, i));
    }
}
