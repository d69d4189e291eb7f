using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Several <see cref="RayState4"/>s as structure of arrays, one ray per lane: chart position, tangent and affine parameter
/// (the null-drift diagnostic is not integrated and stays with each ray). <see cref="AddScaled"/> is
/// <see cref="RayState4.AddScaled"/>'s arithmetic lane by lane, so every lane keeps the bits of its scalar ray.
/// </summary>
public struct RayLanes<T> where T : struct, IDoubleLanes<T>
{
    public T X0, X1, X2, X3, K0, K1, K2, K3, Lambda;

    /// <summary>this + h·d, lane by lane.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly RayLanes<T> AddScaled(in RayLanes<T> d, T h)
    {
        RayLanes<T> r;
        r.X0 = X0 + d.X0 * h; r.X1 = X1 + d.X1 * h; r.X2 = X2 + d.X2 * h; r.X3 = X3 + d.X3 * h;
        r.K0 = K0 + d.K0 * h; r.K1 = K1 + d.K1 * h; r.K2 = K2 + d.K2 * h; r.K3 = K3 + d.K3 * h;
        r.Lambda = Lambda + d.Lambda * h;
        return r;
    }

    /// <summary>Lane <paramref name="lane"/> as a ray state with drift <paramref name="drift"/>.</summary>
    public readonly RayState4 Get(int lane, double drift) =>
        new(new Vector4d(X0[lane], X1[lane], X2[lane], X3[lane]), new Vector4d(K0[lane], K1[lane], K2[lane], K3[lane]), Lambda[lane], drift);

    /// <summary>Writes <paramref name="s"/> (without its drift) into lane <paramref name="lane"/>.</summary>
    public void Set(int lane, in RayState4 s)
    {
        X0[lane] = s.X[0]; X1[lane] = s.X[1]; X2[lane] = s.X[2]; X3[lane] = s.X[3];
        K0[lane] = s.K[0]; K1[lane] = s.K[1]; K2[lane] = s.K[2]; K3[lane] = s.K[3];
        Lambda[lane] = s.Lambda;
    }
}
