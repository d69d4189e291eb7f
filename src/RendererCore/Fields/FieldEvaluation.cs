using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// The refractive index of a field table: n(x) = 1 + Σᵢ δnᵢ(x), each δnᵢ evaluated in its field's local frame and its
/// gradient carried back to world space. The one implementation of the field laws, generic over where the table lives
/// (the CPU's snapshot arrays or a GPU kernel's device buffers); free of classes, spans and throws, so kernels compile it.
/// </summary>
public static class FieldEvaluation
{
    /// <summary>n and ∇n at <paramref name="p"/>, summing every field whose box holds p in ascending field order.</summary>
    public static double IndexAt<TTable>(in TTable table, Double3 p, out Double3 gradient) where TTable : struct, IFieldTable
    {
        double n = 1;
        Double3 g = default;
        int count = table.Count;
        for (int i = 0; i < count; i++)
        {
            if (!table.WorldBounds(i).Contains(p)) continue;
            n += Contribution(in table, i, p, out Double3 gi);
            g += gi;
        }
        gradient = g;
        return n;
    }

    /// <summary>δn of field <paramref name="i"/> at world point <paramref name="p"/> and its world gradient.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static double Contribution<TTable>(in TTable table, int i, Double3 p, out Double3 gradient) where TTable : struct, IFieldTable
    {
        gradient = default;
        if ((table.Flags(i) & FieldFlags.Disabled) != 0) return 0;
        Affine3 localFromWorld = table.LocalFromWorld(i);
        Double3 q = localFromWorld.TransformPoint(p);
        int o = table.ParamOffset(i);
        double rInner = table.Param(o + PackedParamBuffer.RInner);
        double rOuter = table.Param(o + PackedParamBuffer.ROuter);
        double amplitude = table.Param(o + PackedParamBuffer.Amplitude);
        FieldShapeType shape = table.Shape(i);
        FieldCurveType curve = table.Curve(i);

        double rho;
        Double3 dRho;
        if (shape == FieldShapeType.SphereRadial)
        {
            rho = q.Length();
            if (rho > rOuter) return 0;
            dRho = rho > 0 ? q / rho : default;
        }
        else
        {
            if (q.MaxAbsComponent() > rOuter) return 0;
            BoxRadius(q, out rho, out dRho);
        }

        double dn;
        Double3 gq;
        if (curve == FieldCurveType.Expression)
        {
            dn = table.Expression(i, q, out gq) - 1;
        }
        else if (curve >= FieldCurveType.Luneburg)
        {
            double radius = table.Param(o + PackedParamBuffer.ProfileRadius);
            if (!(radius > 0)) radius = rOuter;
            // Luneburg and Eaton are defined inside R only; the fish-eye continues to the support radius.
            if (curve != FieldCurveType.MaxwellFishEye && rho > radius) return 0;
            LensProfiles.TryEval(curve, rho, radius, amplitude, out double n, out double dndrho);
            dn = n - 1;
            gq = dRho * dndrho;
        }
        else
        {
            double u, dudrho;
            if (shape == FieldShapeType.BoxVolume && (table.Flags(i) & FieldFlags.SlabY) != 0)
            {
                u = (q.Y + rOuter) / (2 * rOuter);
                dudrho = 1 / (2 * rOuter);
                dRho = Double3.UnitY;
            }
            else
            {
                double span = rOuter - rInner;
                u = (rho - rInner) / span;
                dudrho = 1 / span;
                if (u <= 0) { u = 0; dudrho = 0; }
            }
            double f = FieldCurves.Eval(curve, u, table.Param(o + PackedParamBuffer.A), table.Param(o + PackedParamBuffer.B),
                table.Param(o + PackedParamBuffer.C), out double dfdu);
            dn = amplitude * f;
            gq = dRho * (amplitude * dfdu * dudrho);
        }

        if (table.Model(i) == MetricModel.GordonMetric) { dn = -dn; gq = -gq; }
        // δn(p) = g(L·p) ⇒ ∇ₚ = Lᵀ ∇_q g.
        gradient = localFromWorld.TransposeTransformVector(gq);
        return dn;
    }

    /// <summary>Box radius ρ = |q|∞ and its gradient (the sign of the dominant axis; ties go to the lowest axis; NaN gives 0, where Math.Sign threw).</summary>
    public static void BoxRadius(Double3 q, out double rho, out Double3 dRho)
    {
        double ax = Math.Abs(q.X), ay = Math.Abs(q.Y), az = Math.Abs(q.Z);
        if (ax >= ay && ax >= az) { rho = ax; dRho = new Double3(ScalarMath.Sign(q.X), 0, 0); }
        else if (ay >= az) { rho = ay; dRho = new Double3(0, ScalarMath.Sign(q.Y), 0); }
        else { rho = az; dRho = new Double3(0, 0, ScalarMath.Sign(q.Z)); }
    }
}
