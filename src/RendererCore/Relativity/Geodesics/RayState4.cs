using System;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Integration state of a geodesic: chart position x^μ, momentum K (the tangent k^μ = dx/dλ for
/// <see cref="GeodesicSystem{TMetric}"/>, the covariant p_μ for <see cref="HamiltonianGeodesicSystem{TMetric}"/>),
/// affine parameter λ, and the largest |g(k,k)| seen so far (set by transports and projectors, not integrated:
/// systems return 0 for it, so integrators carry it through unchanged). Position part: X, λ, drift;
/// momentum part: K.
/// </summary>
public struct RayState4 : IStateVector<RayState4>
{
    public Vector4d X;
    public Vector4d K;
    public double Lambda;
    /// <summary>max |g(k, k)| observed along the ray (null-constraint drift; 0 for an exact null ray).</summary>
    public double ConstraintDrift;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public RayState4(in Vector4d x, in Vector4d k, double lambda = 0, double constraintDrift = 0)
    {
        X = x; K = k; Lambda = lambda; ConstraintDrift = constraintDrift;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly RayState4 AddScaled(in RayState4 d, double h)
    {
        if (Vector256.IsHardwareAccelerated)
        {
            // Same IEEE products and sums as the scalar form (no fused multiply-add), so results are bit-identical.
            var s = Vector256.Create(h);
            RayState4 r;
            Unsafe.SkipInit(out r);
            Writable(ref r.X) = AsVector(in X) + AsVector(in d.X) * s;
            Writable(ref r.K) = AsVector(in K) + AsVector(in d.K) * s;
            r.Lambda = Lambda + h * d.Lambda;
            r.ConstraintDrift = ConstraintDrift + h * d.ConstraintDrift;
            return r;
        }
        return AddScaledScalar(in d, h);
    }

    /// <summary>
    /// <see cref="AddScaled"/> one double at a time: the fallback without 256-bit lanes, and what GPU kernels run
    /// (through <see cref="ScalarRayState4"/>), since kernel compilers cannot translate SIMD intrinsics.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly RayState4 AddScaledScalar(in RayState4 d, double h) =>
        new(Vector4d.AddScaled(in X, in d.X, h), Vector4d.AddScaled(in K, in d.K, h), Lambda + h * d.Lambda,
            ConstraintDrift + h * d.ConstraintDrift);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static ref Vector256<double> Writable(ref Vector4d v) => ref Unsafe.As<Vector4d, Vector256<double>>(ref v);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static ref readonly Vector256<double> AsVector(in Vector4d v) => ref Unsafe.As<Vector4d, Vector256<double>>(ref Unsafe.AsRef(in v));

    public readonly RayState4 PositionPart() => new(in X, default, Lambda, ConstraintDrift);
    public readonly RayState4 MomentumPart() => new(default, in K, 0, 0);

    /// <summary>Scaled max-norm over x^μ, K and λ (the drift diagnostic is not error-controlled).</summary>
    public readonly double ErrorNorm(in RayState4 error, in RayState4 other, double absTol, double relTol)
    {
        // Unrolled: this runs once per step attempt.
        double m = Component(error.Lambda, Lambda, other.Lambda, absTol, relTol);
        m = Math.Max(m, Component(error.X[0], X[0], other.X[0], absTol, relTol));
        m = Math.Max(m, Component(error.X[1], X[1], other.X[1], absTol, relTol));
        m = Math.Max(m, Component(error.X[2], X[2], other.X[2], absTol, relTol));
        m = Math.Max(m, Component(error.X[3], X[3], other.X[3], absTol, relTol));
        m = Math.Max(m, Component(error.K[0], K[0], other.K[0], absTol, relTol));
        m = Math.Max(m, Component(error.K[1], K[1], other.K[1], absTol, relTol));
        m = Math.Max(m, Component(error.K[2], K[2], other.K[2], absTol, relTol));
        return Math.Max(m, Component(error.K[3], K[3], other.K[3], absTol, relTol));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static double Component(double e, double a, double b, double absTol, double relTol) =>
        Math.Abs(e) / (absTol + relTol * Math.Max(Math.Abs(a), Math.Abs(b)));

    /// <summary>Bit-for-bit equality of all ten doubles (x, k, λ, drift), without spans so GPU kernels can run it.</summary>
    public readonly bool SameBits(in RayState4 other) =>
        Same(Lambda, other.Lambda) && Same(ConstraintDrift, other.ConstraintDrift)
        && Same(X[0], other.X[0]) && Same(X[1], other.X[1]) && Same(X[2], other.X[2]) && Same(X[3], other.X[3])
        && Same(K[0], other.K[0]) && Same(K[1], other.K[1]) && Same(K[2], other.K[2]) && Same(K[3], other.K[3]);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool Same(double a, double b) => BitConverter.DoubleToInt64Bits(a) == BitConverter.DoubleToInt64Bits(b);

    public readonly bool IsFinite() => X.IsFinite() && K.IsFinite() && double.IsFinite(Lambda);
}
