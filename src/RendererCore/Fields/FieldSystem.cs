using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// The refractive index of a snapshot's fields: n(x) = 1 + Σᵢ δnᵢ(x), each δnᵢ evaluated in its field's
/// local frame and its gradient carried back to world space. A readonly struct over the snapshot's arrays,
/// so transport code specialised on it pays no dispatch per step.
/// </summary>
public readonly struct FieldSystem : IRefractiveIndexField
{
    /// <summary>Candidate lists longer than this fall back to testing every field's box.</summary>
    private const int MaxCandidates = 64;

    private readonly FieldEntitySOA _fields;
    private readonly float[] _params;
    private readonly FieldTLAS? _tlas;

    public FieldSystem(FieldEntitySOA fields, PackedParamBuffer parameters, FieldTLAS? tlas)
    {
        _fields = fields;
        _params = parameters.RawArray;
        _tlas = tlas;
    }

    public int FieldCount => _fields.Count;

    /// <inheritdoc />
    public double IndexAt(Double3 p, out Double3 gradient)
    {
        double n = 1;
        Double3 g = default;
        int count = _fields.Count;
        if (count == 0) { gradient = default; return 1; }

        if (_tlas is not null && count > 4)
        {
            Span<int> candidates = stackalloc int[MaxCandidates];
            int found = _tlas.CollectPoint(p, candidates);
            if (found <= MaxCandidates)
            {
                // Candidates are summed in ascending field order so results don't depend on tree shape.
                candidates = candidates[..found];
                candidates.Sort();
                foreach (int i in candidates) { n += Contribution(i, p, out Double3 gi); g += gi; }
                gradient = g;
                return n;
            }
        }
        Aabb3[] bounds = _fields.WorldBounds;
        for (int i = 0; i < count; i++)
        {
            if (!bounds[i].Contains(p)) continue;
            n += Contribution(i, p, out Double3 gi);
            g += gi;
        }
        gradient = g;
        return n;
    }

    /// <summary>
    /// Charter's FieldSystem.AccelAt: the ray equation's acceleration d²x/ds² = (∇n − (∇n·t) t) / n
    /// for a ray with unit tangent <paramref name="direction"/>.
    /// </summary>
    public Double3 AccelAt(Double3 p, Double3 direction)
    {
        double n = IndexAt(p, out Double3 g);
        return (g - Double3.Dot(g, direction) * direction) / n;
    }

    /// <summary>δn of field <paramref name="i"/> at world point <paramref name="p"/> and its world gradient.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public double Contribution(int i, Double3 p, out Double3 gradient)
    {
        gradient = default;
        if ((_fields.Flags[i] & FieldFlags.Disabled) != 0) return 0;
        Affine3 localFromWorld = _fields.LocalFromWorld[i];
        Double3 q = localFromWorld.TransformPoint(p);
        int o = _fields.ParamOffset[i];
        double rInner = _params[o + PackedParamBuffer.RInner];
        double rOuter = _params[o + PackedParamBuffer.ROuter];
        double amplitude = _params[o + PackedParamBuffer.Amplitude];
        FieldShapeType shape = _fields.Shape[i];
        FieldCurveType curve = _fields.Curve[i];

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
            dn = _fields.Expressions[_fields.ExpressionIndex[i]].Evaluate(q, out gq) - 1;
        }
        else if (curve >= FieldCurveType.Luneburg)
        {
            double radius = _params[o + PackedParamBuffer.ProfileRadius];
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
            if (shape == FieldShapeType.BoxVolume && (_fields.Flags[i] & FieldFlags.SlabY) != 0)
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
            double f = FieldCurves.Eval(curve, u, _params[o + PackedParamBuffer.A], _params[o + PackedParamBuffer.B],
                _params[o + PackedParamBuffer.C], out double dfdu);
            dn = amplitude * f;
            gq = dRho * (amplitude * dfdu * dudrho);
        }

        if (_fields.Model[i] == MetricModel.GordonMetric) { dn = -dn; gq = -gq; }
        // δn(p) = g(L·p) ⇒ ∇ₚ = Lᵀ ∇_q g.
        gradient = localFromWorld.TransposeTransformVector(gq);
        return dn;
    }

    /// <summary>Box radius ρ = |q|∞ and its gradient (the sign of the dominant axis; ties go to the lowest axis).</summary>
    private static void BoxRadius(Double3 q, out double rho, out Double3 dRho)
    {
        double ax = Math.Abs(q.X), ay = Math.Abs(q.Y), az = Math.Abs(q.Z);
        if (ax >= ay && ax >= az) { rho = ax; dRho = new Double3(Math.Sign(q.X), 0, 0); }
        else if (ay >= az) { rho = ay; dRho = new Double3(0, Math.Sign(q.Y), 0); }
        else { rho = az; dRho = new Double3(0, 0, Math.Sign(q.Z)); }
    }
}
