using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// The refractive index of a snapshot's fields: n(x) = 1 + Σᵢ δnᵢ(x), each δnᵢ evaluated in its field's
/// local frame and its gradient carried back to world space (by <see cref="FieldEvaluation"/>, the code GPU kernels run too).
/// A readonly struct over the snapshot's arrays, so transport code specialised on it pays no dispatch per step; with more
/// than four fields a BVH over their boxes picks the candidates.
/// </summary>
public readonly partial struct FieldSystem : IIndexJumpField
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

    /// <summary>The fields as the table <see cref="FieldEvaluation"/> reads (the same arrays).</summary>
    public SnapshotFieldTable Table => new(_fields, _params);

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
        return FieldEvaluation.IndexAt(Table, p, out gradient);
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
    public double Contribution(int i, Double3 p, out Double3 gradient) => FieldEvaluation.Contribution(Table, i, p, out gradient);

    /// <summary>
    /// Rigorous bounds over the world box <paramref name="box"/>: <paramref name="maxGradient"/> ≥ |∇n| and
    /// <paramref name="minIndex"/> ≤ n at every point of it, from each touching field's profile range over the
    /// box (not from samples). The box lies in a ball of radius r around its centre c, so its local image lies in
    /// the ball of radius ‖L‖₂·r around L·c; the profile radius (|q|, |q|∞ or q_y, all 1-Lipschitz) therefore stays
    /// within ‖L‖₂·r of its value at L·c, and the world gradient Lᵀ∇_q is at most ‖L‖₂ times the local one.
    /// False when a touching field has no analytic bound (Expression curves, Eaton, a Power law with exponent
    /// below 1 at its edge); callers then fall back to sampling.
    /// </summary>
    public bool TryBoundIn(in Aabb3 box, out double maxGradient, out double minIndex)
    {
        double gradient = 0, nMin = 1;
        Double3 center = box.Center;
        double r = 0.5 * box.Extent.Length();
        maxGradient = double.PositiveInfinity; minIndex = double.NegativeInfinity;
        for (int i = 0; i < _fields.Count; i++)
        {
            if ((_fields.Flags[i] & FieldFlags.Disabled) != 0 || !_fields.WorldBounds[i].Overlaps(box)) continue;
            FieldCurveType curve = _fields.Curve[i];
            if (curve == FieldCurveType.Expression) return false;
            Affine3 localFromWorld = _fields.LocalFromWorld[i];
            double stretch = SpectralNorm(localFromWorld) * (1 + 1e-12);
            Double3 qc = localFromWorld.TransformPoint(center);
            double rq = stretch * r;
            int o = _fields.ParamOffset[i];
            double rInner = _params[o + PackedParamBuffer.RInner], rOuter = _params[o + PackedParamBuffer.ROuter];
            double amplitude = _params[o + PackedParamBuffer.Amplitude];
            bool sphere = _fields.Shape[i] == FieldShapeType.SphereRadial;
            double rhoC = sphere ? qc.Length() : qc.MaxAbsComponent();
            if (rhoC - rq > rOuter) continue; // the box misses the support
            bool fullyInside = rhoC + rq <= rOuter;
            double rho0 = Math.Max(0, rhoC - rq), rho1 = Math.Min(rOuter, rhoC + rq);

            double dnLo, dnHi, slope;
            if (curve >= FieldCurveType.Luneburg)
            {
                double radius = _params[o + PackedParamBuffer.ProfileRadius];
                if (!(radius > 0)) radius = rOuter;
                if (curve != FieldCurveType.MaxwellFishEye)
                {
                    if (rho0 > radius) continue; // outside the lens proper: no contribution
                    if (rho1 > radius) { rho1 = radius; fullyInside = false; }
                }
                if (!LensProfiles.Bounds(curve, rho0, rho1, radius, amplitude, out double n0, out double n1, out slope)) return false;
                dnLo = n0 - 1; dnHi = n1 - 1;
            }
            else
            {
                double u0, u1, dudrho;
                if (!sphere && (_fields.Flags[i] & FieldFlags.SlabY) != 0)
                {
                    dudrho = 1 / (2 * rOuter);
                    u0 = Math.Clamp((qc.Y - rq + rOuter) * dudrho, 0, 1);
                    u1 = Math.Clamp((qc.Y + rq + rOuter) * dudrho, 0, 1);
                }
                else
                {
                    dudrho = 1 / (rOuter - rInner);
                    u0 = Math.Clamp((rho0 - rInner) * dudrho, 0, 1);
                    u1 = Math.Clamp((rho1 - rInner) * dudrho, 0, 1);
                }
                if (!FieldCurves.Bounds(curve, u0, u1, _params[o + PackedParamBuffer.A], _params[o + PackedParamBuffer.B],
                        _params[o + PackedParamBuffer.C], out double f0, out double f1, out double slopeU)) return false;
                dnLo = Math.Min(amplitude * f0, amplitude * f1);
                dnHi = Math.Max(amplitude * f0, amplitude * f1);
                slope = Math.Abs(amplitude) * slopeU * dudrho;
            }
            if (_fields.Model[i] == MetricModel.GordonMetric) (dnLo, dnHi) = (-dnHi, -dnLo);
            // Where the box reaches past the support the field contributes 0 there.
            if (!fullyInside) dnLo = Math.Min(dnLo, 0);
            gradient += stretch * slope;
            nMin += dnLo;
        }
        maxGradient = gradient; minIndex = nMin;
        return true;
    }

    /// <summary>Largest singular value of the linear part: √λmax(MᵀM), by the closed form for symmetric 3×3 matrices.</summary>
    private static double SpectralNorm(in Affine3 m)
    {
        Double3 c0 = m.Column(0), c1 = m.Column(1), c2 = m.Column(2);
        double a00 = Double3.Dot(c0, c0), a11 = Double3.Dot(c1, c1), a22 = Double3.Dot(c2, c2);
        double a01 = Double3.Dot(c0, c1), a02 = Double3.Dot(c0, c2), a12 = Double3.Dot(c1, c2);
        double off = a01 * a01 + a02 * a02 + a12 * a12;
        double lambda;
        if (off <= 1e-30 * (a00 * a00 + a11 * a11 + a22 * a22)) lambda = Math.Max(a00, Math.Max(a11, a22));
        else
        {
            double q = (a00 + a11 + a22) / 3;
            double p = Math.Sqrt(((a00 - q) * (a00 - q) + (a11 - q) * (a11 - q) + (a22 - q) * (a22 - q) + 2 * off) / 6);
            double b00 = (a00 - q) / p, b11 = (a11 - q) / p, b22 = (a22 - q) / p, b01 = a01 / p, b02 = a02 / p, b12 = a12 / p;
            double det = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
            double phi = Math.Acos(Math.Clamp(det / 2, -1, 1)) / 3;
            lambda = q + 2 * p * Math.Cos(phi);
        }
        // Never below the largest column norm (a lower bound of ‖M‖₂), which guards the closed form's rounding.
        return Math.Sqrt(Math.Max(lambda, Math.Max(a00, Math.Max(a11, a22))));
    }
}
