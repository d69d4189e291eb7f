using System;

namespace XPrimeRay.RendererCore.Common;

/// <summary>
/// Double-precision exp, log, pow, sin, cos, atan, atan2, asin and acos from additions, multiplications, one division, FMA and bit moves only: the forms a GPU
/// kernel compiler can emit where the device has no such instruction (PTX has none for double exp, log, pow or trigonometry, and ILGPU
/// would otherwise need NVIDIA libdevice). The physics keeps calling <see cref="Math"/>; the GPU backend redirects those calls
/// here when it compiles for CUDA, so CPU results are unchanged.
/// </summary>
/// <remarks>
/// <para><b>Method.</b> exp: x = k·ln 2 + r with ln 2 split in two (Cody–Waite; k·ln2Hi is exact for |k| ≤ 2¹¹),
/// |r| ≤ ln 2 / 2, e^r by its Taylor polynomial to degree 13 (truncation ≤ r¹⁴/14! ≈ 4·10⁻¹⁸ relative), scaled by 2^k through the
/// exponent bits. log: x = m·2^e with m ∈ [√½, √2), log m = 2 atanh s, s = (m − 1)/(m + 1), |s| ≤ 0.1716, the atanh series
/// to s²³ (truncation ≈ 10⁻¹⁹), plus e·ln 2 in two parts. pow: exp(y·log x) with log x kept as a head and a tail, and
/// y·log x formed with an FMA error term, so the result's error grows with |y| only through log m's own rounding.
/// sin/cos: x = q·π/2 + r with π/2 in three parts, Taylor polynomials on |r| ≤ π/4 (to r¹⁷ and r¹⁸). atan: 1/x above 1,
/// π/4 + atan((a − 1)/(a + 1)) above tan(π/8), then the series to t⁴³; atan2, asin and acos from it.</para>
/// <para><b>Accuracy</b> (measured against <see cref="Math"/> by the GPU backend's tests, see docs/VALIDATION.md): exp within
/// 1 ulp over [−708, 708], log within 1 ulp over [10⁻³⁰⁷, 10³⁰⁷], pow within 2 ulp for x ∈ [10⁻¹², 10¹²], |y| ≤ 8 (the step
/// controller's err^(−1/(order+1)) and the GRIN Power law's (1 − u)^b); sin and cos within 1 ulp (10⁻¹⁷ absolute near their
/// zeros) for angles up to 4π, atan within 2 ulp, atan2, asin and acos within 3 ulp. Subnormal results of exp lose their last bits to a
/// second rounding. Special values follow IEEE 754 / <see cref="Math"/> (NaN, ±∞, 0, pow's negative bases with integer y).</para>
/// </remarks>
public static class DeviceMath
{
    private const double InvLn2 = 1.44269504088896338700e+00;
    private const double Ln2Hi = 6.93147180369123816490e-01; // 0x3FE62E42FEE00000: 32 significant bits, so k·Ln2Hi is exact
    private const double Ln2Lo = 1.90821492927058770002e-10;
    private const double Sqrt2 = 1.41421356237309504880;

    /// <summary>e^<paramref name="x"/>.</summary>
    public static double Exp(double x) => ExpWithTail(x, 0);

    /// <summary>The natural logarithm of <paramref name="x"/>.</summary>
    public static double Log(double x)
    {
        if (!(x > 0)) return x == 0 ? double.NegativeInfinity : double.NaN;
        if (x == double.PositiveInfinity) return x;
        LogHeadTail(x, out double head, out double tail);
        return head + tail;
    }

    /// <summary><paramref name="x"/> raised to <paramref name="y"/>, with <see cref="Math.Pow"/>'s special cases.</summary>
    public static double Pow(double x, double y)
    {
        if (y == 0 || x == 1) return 1;
        if (double.IsNaN(x) || double.IsNaN(y)) return double.NaN;
        double sign = 1;
        if (x < 0)
        {
            // Only integer powers of a negative base are real; |y| ≥ 2⁵³ is an even integer.
            double ay = Math.Abs(y);
            if (ay < 9007199254740992.0)
            {
                long n = (long)y;
                if (n != y) return double.NaN;
                if ((n & 1) != 0) sign = -1;
            }
            else if (double.IsInfinity(y)) return x == -1 ? 1 : (-x > 1) == (y > 0) ? double.PositiveInfinity : 0;
            x = -x;
        }
        if (x == 0) return y > 0 ? sign * 0.0 : sign * double.PositiveInfinity;
        if (double.IsInfinity(x)) return y > 0 ? sign * double.PositiveInfinity : sign * 0.0;
        if (double.IsInfinity(y)) return (x > 1) == (y > 0) ? double.PositiveInfinity : 0;
        LogHeadTail(x, out double head, out double tail);
        double t = y * head;
        double err = Math.FusedMultiplyAdd(y, head, -t) + y * tail;
        return sign * ExpWithTail(t, err);
    }

    private const double PioHi = 1.57079632673412561417e+00; // π/2 in three parts (Cody–Waite): 33 + 33 + 53 bits
    private const double PioMid = 6.07710050630396597660e-11;
    private const double PioLo = 2.02226624879595063154e-21;
    private const double TwoOverPi = 6.36619772367581382433e-01;
    private const double PiOver4 = 7.85398163397448278999e-01;
    private const double PiOver2 = 1.57079632679489655800e+00;
    private const double Pi = 3.14159265358979311600e+00;

    /// <summary>sin <paramref name="x"/> (argument reduction exact to ≈ 2⁻¹¹⁹·|x|, so accurate for |x| ≲ 10⁵; angles here are ≤ 2π).</summary>
    public static double Sin(double x)
    {
        int q = Quadrant(x, out double r);
        return (q & 1) == 0 ? ((q & 2) == 0 ? SinPoly(r) : -SinPoly(r)) : ((q & 2) == 0 ? CosPoly(r) : -CosPoly(r));
    }

    /// <summary>cos <paramref name="x"/> (as <see cref="Sin"/>).</summary>
    public static double Cos(double x)
    {
        int q = Quadrant(x, out double r);
        return (q & 1) == 0 ? ((q & 2) == 0 ? CosPoly(r) : -CosPoly(r)) : ((q & 2) == 0 ? -SinPoly(r) : SinPoly(r));
    }

    /// <summary>atan <paramref name="x"/> ∈ [−π/2, π/2].</summary>
    public static double Atan(double x)
    {
        if (double.IsNaN(x)) return x;
        double a = Math.Abs(x), result;
        if (a > 1) result = PiOver2 - AtanReduced(1 / a); // atan a = π/2 − atan(1/a)
        else result = AtanReduced(a);
        return x < 0 ? -result : result;
    }

    /// <summary>atan2(<paramref name="y"/>, <paramref name="x"/>) ∈ [−π, π], with <see cref="Math.Atan2"/>'s quadrants and zeros.</summary>
    public static double Atan2(double y, double x)
    {
        if (double.IsNaN(x) || double.IsNaN(y)) return double.NaN;
        if (y == 0) return x > 0 || (x == 0 && BitConverter.DoubleToInt64Bits(x) >= 0) ? y : (BitConverter.DoubleToInt64Bits(y) < 0 ? -Pi : Pi);
        if (x == 0) return y > 0 ? PiOver2 : -PiOver2;
        double ay = Math.Abs(y), ax = Math.Abs(x), t;
        if (double.IsInfinity(ax) || double.IsInfinity(ay))
            t = double.IsInfinity(ax) ? (double.IsInfinity(ay) ? PiOver4 : 0) : PiOver2;
        else t = ay <= ax ? AtanReduced(ay / ax) : PiOver2 - AtanReduced(ax / ay);
        if (x < 0) t = Pi - t;
        return y < 0 ? -t : t;
    }

    /// <summary>acos <paramref name="x"/> ∈ [0, π] (NaN outside [−1, 1]).</summary>
    public static double Acos(double x)
    {
        if (!(Math.Abs(x) <= 1)) return double.NaN;
        return Atan2(Math.Sqrt((1 - x) * (1 + x)), x);
    }

    /// <summary>asin <paramref name="x"/> ∈ [−π/2, π/2] (NaN outside [−1, 1]).</summary>
    public static double Asin(double x)
    {
        if (!(Math.Abs(x) <= 1)) return double.NaN;
        return Atan2(x, Math.Sqrt((1 - x) * (1 + x)));
    }

    /// <summary>x = q·π/2 + r, |r| ≤ π/4; returns q mod 4.</summary>
    private static int Quadrant(double x, out double r)
    {
        double k = (long)(x * TwoOverPi + (x < 0 ? -0.5 : 0.5)); // nearest integer by truncation: a native conversion on devices
        r = ((x - k * PioHi) - k * PioMid) - k * PioLo;
        return (int)((long)k & 3);
    }

    /// <summary>sin r for |r| ≤ π/4: Taylor to r¹⁷ (truncation ≤ r¹⁹/19! ≈ 10⁻¹⁹).</summary>
    private static double SinPoly(double r)
    {
        double z = r * r;
        double p = -1.0 / 355687428096000.0; // −1/17!: the series' coefficients, highest first, in z = r²
        p = p * z + 1.0 / 1307674368000.0;
        p = p * z - 1.0 / 6227020800.0;
        p = p * z + 1.0 / 39916800.0;
        p = p * z - 1.0 / 362880.0;
        p = p * z + 1.0 / 5040.0;
        p = p * z - 1.0 / 120.0;
        p = p * z + 1.0 / 6.0;
        return r - r * z * p;
    }

    /// <summary>cos r for |r| ≤ π/4: Taylor to r¹⁸ (truncation ≤ r²⁰/20! ≈ 3·10⁻²¹).</summary>
    private static double CosPoly(double r)
    {
        double z = r * r;
        double p = 1.0 / 6402373705728000.0; // 1/18!
        p = p * z - 1.0 / 20922789888000.0;
        p = p * z + 1.0 / 87178291200.0;
        p = p * z - 1.0 / 479001600.0;
        p = p * z + 1.0 / 3628800.0;
        p = p * z - 1.0 / 40320.0;
        p = p * z + 1.0 / 720.0;
        p = p * z - 1.0 / 24.0;
        p = p * z + 0.5;
        return 1 - z * p;
    }

    /// <summary>atan a for 0 ≤ a ≤ 1: a &gt; tan(π/8) through atan a = π/4 + atan((a − 1)/(a + 1)), then the series to t⁴³ (|t| ≤ 0.4143).</summary>
    private static double AtanReduced(double a)
    {
        double offset = 0, t = a;
        if (a > 0.41421356237309503) { t = (a - 1) / (a + 1); offset = PiOver4; }
        double z = t * t;
        double p = 1.0 / 43;
        for (int n = 41; n >= 3; n -= 2) p = p * -z + 1.0 / n;
        return offset + (t - t * z * p);
    }

    /// <summary>e^(x + tail) for a small correction <paramref name="tail"/> (|tail| ≲ ulp(x)).</summary>
    private static double ExpWithTail(double x, double tail)
    {
        if (double.IsNaN(x)) return x;
        if (x > 709.782712893384) return double.PositiveInfinity;
        if (x < -745.1332191019412) return 0;
        int k = (int)(x * InvLn2 + (x < 0 ? -0.5 : 0.5));
        double r = (x - k * Ln2Hi) - k * Ln2Lo + tail;
        double p = 1.0 / 6227020800.0; // 1/13!
        p = p * r + 1.0 / 479001600.0;
        p = p * r + 1.0 / 39916800.0;
        p = p * r + 1.0 / 3628800.0;
        p = p * r + 1.0 / 362880.0;
        p = p * r + 1.0 / 40320.0;
        p = p * r + 1.0 / 5040.0;
        p = p * r + 1.0 / 720.0;
        p = p * r + 1.0 / 120.0;
        p = p * r + 1.0 / 24.0;
        p = p * r + 1.0 / 6.0;
        p = p * r + 0.5;
        p = p * r * r + r; // e^r − 1, so the leading 1 is added once, last
        p += 1;
        if (k > 1023) return p * TwoTo(1023) * TwoTo(k - 1023);
        if (k < -1022) return p * TwoTo(k + 1000) * TwoTo(-1000);
        return p * TwoTo(k);
    }

    /// <summary>log x = head + tail for finite x &gt; 0, the tail holding the head's rounding error.</summary>
    private static void LogHeadTail(double x, out double head, out double tail)
    {
        int e = 0;
        if (x < 2.2250738585072014e-308) { x *= 18014398509481984.0; e = -54; } // subnormal: scale by 2⁵⁴
        long bits = BitConverter.DoubleToInt64Bits(x);
        e += (int)((bits >> 52) & 0x7FF) - 1023;
        double m = BitConverter.Int64BitsToDouble((bits & 0x000FFFFFFFFFFFFFL) | 0x3FF0000000000000L);
        if (m > Sqrt2) { m *= 0.5; e++; }
        double f = m - 1; // exact (Sterbenz)
        double s = f / (2 + f);
        double z = s * s;
        double q = 1.0 / 23;
        q = q * z + 1.0 / 21;
        q = q * z + 1.0 / 19;
        q = q * z + 1.0 / 17;
        q = q * z + 1.0 / 15;
        q = q * z + 1.0 / 13;
        q = q * z + 1.0 / 11;
        q = q * z + 1.0 / 9;
        q = q * z + 1.0 / 7;
        q = q * z + 1.0 / 5;
        q = q * z + 1.0 / 3;
        // log m = 2 atanh s = 2s + 2s·z·q with s's own rounding error carried: s·(2 + f) − f = 2s − f + s·f, where 2s − f is
        // exact (Sterbenz: 2s ∈ f·[0.83, 1.17]), so one FMA gives the residual and s + sLo is s to about 2⁻¹⁰⁶ relative.
        double sLo = Math.FusedMultiplyAdd(-s, f, f - 2 * s) / (2 + f);
        double small = 2 * sLo + 2 * s * (z * q);
        double eHi = e * Ln2Hi, big = 2 * s;
        head = eHi + big;
        double bb = head - eHi; // two-sum of eHi and big
        tail = (eHi - (head - bb)) + (big - bb) + (small + e * Ln2Lo);
        double h2 = head + tail;
        tail -= h2 - head;
        head = h2;
    }

    /// <summary>2^k for k ∈ [−1022, 1023], from the exponent bits.</summary>
    private static double TwoTo(int k) => BitConverter.Int64BitsToDouble((long)(k + 1023) << 52);
}
