using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// A <see cref="RayState4"/> whose arithmetic never uses SIMD intrinsics (<see cref="RayState4.AddScaledScalar"/>): the
/// state GPU kernels integrate, through <see cref="ScalarStateIntegrator{TInner}"/>. Its operations are
/// <see cref="RayState4"/>'s own (the same IEEE products and sums), so both give bit-identical results. The fields are
/// repeated rather than wrapping a <see cref="RayState4"/>: ILGPU flattens nested structs and then mistypes the wrapped field.
/// </summary>
public struct ScalarRayState4 : IStateVector<ScalarRayState4>
{
    public Vector4d X;
    public Vector4d K;
    public double Lambda;
    public double ConstraintDrift;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public ScalarRayState4(in RayState4 s)
    {
        X = s.X; K = s.K; Lambda = s.Lambda; ConstraintDrift = s.ConstraintDrift;
    }

    /// <summary>The same state as a <see cref="RayState4"/>.</summary>
    public readonly RayState4 State
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        get => new(in X, in K, Lambda, ConstraintDrift);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly ScalarRayState4 AddScaled(in ScalarRayState4 d, double h) => new(State.AddScaledScalar(d.State, h));

    public readonly ScalarRayState4 PositionPart() => new(State.PositionPart());
    public readonly ScalarRayState4 MomentumPart() => new(State.MomentumPart());

    public readonly double ErrorNorm(in ScalarRayState4 error, in ScalarRayState4 other, double absTol, double relTol) =>
        State.ErrorNorm(error.State, other.State, absTol, relTol);

    public readonly bool SameBits(in ScalarRayState4 other) => State.SameBits(other.State);
}
