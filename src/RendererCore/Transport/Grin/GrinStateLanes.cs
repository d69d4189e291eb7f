using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// Several <see cref="GrinState"/>s as structure of arrays, one ray per lane: position, optical momentum and arc length.
/// </summary>
/// <remarks>Sequential: the lane stepper walks the seven components as one run.</remarks>
[StructLayout(LayoutKind.Sequential)]
public struct GrinStateLanes<T> where T : struct, IDoubleLanes<T>
{
    public T X, Y, Z, Px, Py, Pz, S;

    /// <summary>Lane <paramref name="lane"/> as a state.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly GrinState Get(int lane)
    {
        ref double p = ref Unsafe.Add(ref Unsafe.As<T, double>(ref Unsafe.AsRef(in X)), lane);
        int n = T.Count;
        return new GrinState(new Double3(p, Unsafe.Add(ref p, n), Unsafe.Add(ref p, 2 * n)),
            new Double3(Unsafe.Add(ref p, 3 * n), Unsafe.Add(ref p, 4 * n), Unsafe.Add(ref p, 5 * n)), Unsafe.Add(ref p, 6 * n));
    }

    /// <summary>Writes <paramref name="s"/> into lane <paramref name="lane"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Set(int lane, in GrinState s)
    {
        ref double p = ref Unsafe.Add(ref Unsafe.As<T, double>(ref X), lane);
        int n = T.Count;
        p = s.X.X; Unsafe.Add(ref p, n) = s.X.Y; Unsafe.Add(ref p, 2 * n) = s.X.Z;
        Unsafe.Add(ref p, 3 * n) = s.P.X; Unsafe.Add(ref p, 4 * n) = s.P.Y; Unsafe.Add(ref p, 5 * n) = s.P.Z;
        Unsafe.Add(ref p, 6 * n) = s.S;
    }
}
