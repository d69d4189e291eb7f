using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// <see cref="KerrSchildMetric.GeodesicAcceleration"/> over lanes: the same formulas in the same operation order (each
/// scalar constant product such as 2M or 4a² formed first, as the scalar code's left-to-right evaluation does), so every
/// lane is bit-identical to the scalar acceleration of its ray (tests compare them bit for bit on random states).
/// </summary>
/// <remarks>
/// A second text of the scalar formulas rather than the scalar metric calling this one: GPU kernels compile
/// <see cref="KerrSchildMetric"/> with ILGPU, and routing their hot path through generic static abstract operators is
/// untried there; the tests hold this text to the scalar one bit for bit instead.
/// </remarks>
public readonly struct KerrSchildLaneField : IGeodesicLaneField
{
    private readonly double _mass, _spin;

    public KerrSchildLaneField(in KerrSchildMetric metric) { _mass = metric.Mass; _spin = metric.Spin; }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Acceleration<T>(T x, T y, T z, T k0, T kx, T ky, T kz, out T a0, out T a1, out T a2, out T a3)
        where T : struct, IDoubleLanes<T>
    {
        double a = _spin, sa2 = _spin * _spin, m = _mass;
        T one = T.Broadcast(1), half = T.Broadcast(0.5), two = T.Broadcast(2), A = T.Broadcast(a), A2 = T.Broadcast(sa2);
        T twoM = T.Broadcast(2 * m), fourA2 = T.Broadcast(4 * sa2), threeA2 = T.Broadcast(3 * sa2);

        // The pieces f, l_i, ∂f, ∂l (KerrSchildMetric.PiecesAt).
        T w = x * x + y * y + z * z - A2;
        T d = T.Sqrt(w * w + fourA2 * z * z);
        T r = T.Sqrt(half * (w + d));
        T r2 = r * r, s = r2 + A2, n = r2 * r2 + A2 * z * z;
        T invS = one / s, invR = one / r, invD = one / d, invN = one / n;
        T f = twoM * r2 * r * invN;
        T l1 = (r * x + A * y) * invS, l2 = (r * y - A * x) * invS, l3 = z * invR;
        T drx = r * x * invD, dry = r * y * invD, drz = z * s * invR * invD;
        T fc = twoM * r2 * invN * invN, fr = fc * (threeA2 * z * z - r2 * r2);
        T fx = fr * drx, fy = fr * dry, fz = fr * drz - fc * two * A2 * r * z;
        T cx = (x - two * r * l1) * invS, cy = (y - two * r * l2) * invS, cz = -z * invR * invR;
        T rs = r * invS, As = A * invS;
        T lxx = cx * drx + rs, lxy = cy * drx - As, lxz = cz * drx;
        T lyx = cx * dry + As, lyy = cy * dry + rs, lyz = cz * dry;
        T lzx = cx * drz, lzy = cy * drz, lzz = cz * drz + invR;

        // The contraction and raising (KerrSchildMetric.GeodesicAcceleration).
        T sigma = k0 + l1 * kx + l2 * ky + l3 * kz;
        T dF = kx * fx + ky * fy + kz * fz;
        T dl1 = kx * lxx + ky * lyx + kz * lzx, dl2 = kx * lxy + ky * lyy + kz * lzy, dl3 = kx * lxz + ky * lyz + kz * lzz;
        T kDl = kx * dl1 + ky * dl2 + kz * dl3;
        T gx = lxx * kx + lxy * ky + lxz * kz, gy = lyx * kx + lyy * ky + lyz * kz, gz = lzx * kx + lzy * ky + lzz * kz;
        T at = dF * sigma + f * kDl, fs = f * sigma, hs2 = half * sigma * sigma;
        T ax = l1 * at + fs * (dl1 - gx) - hs2 * fx;
        T ay = l2 * at + fs * (dl2 - gy) - hs2 * fy;
        T az = l3 * at + fs * (dl3 - gz) - hs2 * fz;
        T la = -at + l1 * ax + l2 * ay + l3 * az;
        a0 = at - f * la; a1 = f * l1 * la - ax; a2 = f * l2 * la - ay; a3 = f * l3 * la - az;
    }

    /// <summary>
    /// <see cref="KerrSchildMetric.Metric"/> (its <c>Fields</c> and the packed g) and <see cref="Tensors.Metric4.Norm"/> of k, over
    /// (k^t)², in their operation order; the radius is <see cref="KerrSchildMetric.RadiusAt"/>.
    /// </summary>
    [MethodImpl(MethodImplOptions.NoInlining)] // a body of its own, so the lane operators inside are inlined (see the stepper's DenseX)
    public void NullViolation<T>(T x, T y, T z, T k0, T k1, T k2, T k3, out T violation, out T orbitalRadius) where T : struct, IDoubleLanes<T>
    {
        double a = _spin, sa2 = _spin * _spin;
        T one = T.Broadcast(1), A = T.Broadcast(a), A2 = T.Broadcast(sa2), AA = T.Broadcast(a * a);
        T w = x * x + y * y + z * z - A2;
        T r = T.Sqrt(T.Broadcast(0.5) * (w + T.Sqrt(w * w + T.Broadcast(4 * sa2) * z * z)));
        T invS = one / (r * r + AA);
        T f = T.Broadcast(2 * _mass) * r * r * r / (r * r * r * r + AA * z * z);
        T l1 = (r * x + A * y) * invS, l2 = (r * y - A * x) * invS, l3 = z / r;
        T c0 = T.Broadcast(-1) + f, c1 = f * l1, c2 = f * l2, c3 = f * l3;
        T c4 = one + f * l1 * l1, c5 = f * l1 * l2, c6 = f * l1 * l3, c7 = one + f * l2 * l2, c8 = f * l2 * l3, c9 = one + f * l3 * l3;
        T norm = c0 * k0 * k0 + c4 * k1 * k1 + c7 * k2 * k2 + c9 * k3 * k3
            + T.Broadcast(2) * (c1 * k0 * k1 + c2 * k0 * k2 + c3 * k0 * k3 + c5 * k1 * k2 + c6 * k1 * k3 + c8 * k2 * k3);
        violation = T.Abs(norm) / (k0 * k0);
        orbitalRadius = r;
    }
}
