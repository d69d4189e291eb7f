using System;

namespace XPrimeRay.SceneHost.Validation;

/// <summary>Reference special functions and quadrature for the validation oracles (independent of the renderer).</summary>
public static class SpecialFunctions
{
    /// <summary>Carlson's symmetric elliptic integral R_F(x, y, z) by the duplication theorem (relative accuracy ~1e-15).</summary>
    public static double CarlsonRF(double x, double y, double z)
    {
        for (int i = 0; i < 200; i++)
        {
            double sx = Math.Sqrt(x), sy = Math.Sqrt(y), sz = Math.Sqrt(z);
            double lambda = sx * sy + sy * sz + sz * sx;
            x = 0.25 * (x + lambda); y = 0.25 * (y + lambda); z = 0.25 * (z + lambda);
            double mean = (x + y + z) / 3;
            double dx = 1 - x / mean, dy = 1 - y / mean, dz = 1 - z / mean;
            if (Math.Max(Math.Abs(dx), Math.Max(Math.Abs(dy), Math.Abs(dz))) < 1e-4)
            {
                // Taylor series in the deviations (Carlson 1995, eq. 2.2), error O(d⁶) < 1e-20 here.
                double e2 = dx * dy - dz * dz, e3 = dx * dy * dz;
                return (1 - e2 / 10 + e3 / 14 + e2 * e2 / 24 - 3 * e2 * e3 / 44) / Math.Sqrt(mean);
            }
        }
        return double.NaN;
    }

    /// <summary>Incomplete elliptic integral of the first kind F(φ, k) = sin φ · R_F(cos²φ, 1 − k² sin²φ, 1).</summary>
    public static double EllipticF(double phi, double k)
    {
        double s = Math.Sin(phi), c = Math.Cos(phi);
        return s * CarlsonRF(c * c, 1 - k * k * s * s, 1);
    }

    /// <summary>Complete elliptic integral of the first kind K(k).</summary>
    public static double EllipticK(double k) => CarlsonRF(0, 1 - k * k, 1);

    /// <summary>Composite 20-point Gauss–Legendre on <paramref name="panels"/> equal panels of [a, b].</summary>
    public static double GaussLegendre(Func<double, double> f, double a, double b, int panels)
    {
        double sum = 0, h = (b - a) / panels;
        for (int p = 0; p < panels; p++)
        {
            double mid = a + (p + 0.5) * h, half = 0.5 * h;
            for (int i = 0; i < Nodes.Length; i++)
                sum += Weights[i] * (f(mid - half * Nodes[i]) + f(mid + half * Nodes[i])) * half;
        }
        return sum;
    }

    // Positive nodes and weights of the 20-point Gauss–Legendre rule.
    private static readonly double[] Nodes =
    [
        0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271, 0.6360536807265150,
        0.7463319064601508, 0.8391169718222188, 0.9122344282513259, 0.9639719272779138, 0.9931285991850949,
    ];
    private static readonly double[] Weights =
    [
        0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766, 0.1181945319615184,
        0.1019301198172404, 0.0832767415767048, 0.0626720483341091, 0.0406014298003869, 0.0176140071391521,
    ];
}
