using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Several <see cref="RayState4"/>s as structure of arrays, one ray per lane: chart position, tangent and affine parameter
/// (the null-drift diagnostic is not integrated and stays with each ray). <see cref="AddScaled"/> is
/// <see cref="RayState4.AddScaled"/>'s arithmetic lane by lane, so every lane keeps the bits of its scalar ray.
/// </summary>
/// <remarks>Sequential: the lane stepper walks the nine components as one run.</remarks>
[StructLayout(LayoutKind.Sequential)]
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
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly RayState4 Get(int lane, double drift)
    {
        ref double p = ref Unsafe.Add(ref Unsafe.As<T, double>(ref Unsafe.AsRef(in X0)), lane);
        int n = T.Count;
        return new RayState4(new Vector4d(p, Unsafe.Add(ref p, n), Unsafe.Add(ref p, 2 * n), Unsafe.Add(ref p, 3 * n)),
            new Vector4d(Unsafe.Add(ref p, 4 * n), Unsafe.Add(ref p, 5 * n), Unsafe.Add(ref p, 6 * n), Unsafe.Add(ref p, 7 * n)), Unsafe.Add(ref p, 8 * n), drift);
    }

    /// <summary>Writes <paramref name="s"/> (without its drift) into lane <paramref name="lane"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Set(int lane, in RayState4 s)
    {
        ref double p = ref Unsafe.Add(ref Unsafe.As<T, double>(ref X0), lane);
        int n = T.Count;
        p = s.X[0]; Unsafe.Add(ref p, n) = s.X[1]; Unsafe.Add(ref p, 2 * n) = s.X[2]; Unsafe.Add(ref p, 3 * n) = s.X[3];
        Unsafe.Add(ref p, 4 * n) = s.K[0]; Unsafe.Add(ref p, 5 * n) = s.K[1]; Unsafe.Add(ref p, 6 * n) = s.K[2]; Unsafe.Add(ref p, 7 * n) = s.K[3];
        Unsafe.Add(ref p, 8 * n) = s.Lambda;
    }
}
