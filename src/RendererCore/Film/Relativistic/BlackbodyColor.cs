using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Film.Relativistic;

/// <summary>
/// Linear-sRGB radiance of a Planck spectrum B_λ(T): ∫ B_λ x̄ȳz̄ dλ over 380–780 nm (5 nm steps) with the
/// multi-lobe Gaussian fit of the CIE 1931 matching functions (Wyman, Sloan &amp; Shirley 2013), then the
/// XYZ → linear sRGB (D65) matrix, negative (out-of-gamut) channels clipped. Absolute: the same units for
/// every T, so redshifted temperatures keep their relative brightness (g³B_{ν/g}(T) = B_ν(gT)). Tabulated once
/// on a log-T grid (10 K … 10⁶ K, linear interpolation in ln T); above the grid the Rayleigh–Jeans tail
/// (∝ T) extrapolates, below it is black.
/// </summary>
public static class BlackbodyColor
{
    private const double MinT = 10, MaxT = 1e6;
    private const int Entries = 2048;
    /// <summary>Second radiation constant hc/k in nm·K.</summary>
    private const double C2 = 1.438776877e7;
    private static readonly Double3[] Table = Build();
    private static readonly double LogStep = Math.Log(MaxT / MinT) / (Entries - 1);

    /// <summary>Linear sRGB of a blackbody at <paramref name="kelvin"/> (arbitrary but T-independent units).</summary>
    public static Double3 Radiance(double kelvin)
    {
        if (!(kelvin > MinT)) return default;
        if (kelvin >= MaxT) return Table[Entries - 1] * (kelvin / MaxT);
        double f = Math.Log(kelvin / MinT) / LogStep;
        int i = Math.Min((int)f, Entries - 2);
        return Double3.Lerp(Table[i], Table[i + 1], f - i);
    }

    /// <summary>CIE Y (luminance) of <see cref="Radiance"/>'s spectrum, for normalising.</summary>
    public static double Luminance(double kelvin)
    {
        Double3 c = Radiance(kelvin);
        return 0.2126 * c.X + 0.7152 * c.Y + 0.0722 * c.Z;
    }

    private static Double3[] Build()
    {
        var t = new Double3[Entries];
        double step = Math.Log(MaxT / MinT) / (Entries - 1);
        for (int i = 0; i < Entries; i++) t[i] = Integrate(MinT * Math.Exp(i * step));
        return t;
    }

    private static Double3 Integrate(double kelvin)
    {
        double X = 0, Y = 0, Z = 0;
        for (double l = 380; l <= 780; l += 5)
        {
            double x = C2 / (l * kelvin);
            double b = Math.Pow(l * 1e-3, -5) / (x < 1e-5 ? x * (1 + 0.5 * x) : Math.Exp(x) - 1); // λ in µm keeps numbers near 1
            X += b * (1.056 * Lobe(l, 599.8, 37.9, 31.0) + 0.362 * Lobe(l, 442.0, 16.0, 26.7) - 0.065 * Lobe(l, 501.1, 20.4, 26.2));
            Y += b * (0.821 * Lobe(l, 568.8, 46.9, 40.5) + 0.286 * Lobe(l, 530.9, 16.3, 31.1));
            Z += b * (1.217 * Lobe(l, 437.0, 11.8, 36.0) + 0.681 * Lobe(l, 459.0, 26.0, 13.8));
        }
        double r = 3.2406 * X - 1.5372 * Y - 0.4986 * Z;
        double g = -0.9689 * X + 1.8758 * Y + 0.0415 * Z;
        double bl = 0.0557 * X - 0.2040 * Y + 1.0570 * Z;
        return new Double3(Math.Max(0, r), Math.Max(0, g), Math.Max(0, bl)) * 5e-3;
    }

    private static double Lobe(double l, double mu, double below, double above)
    {
        double s = (l - mu) / (l < mu ? below : above);
        return Math.Exp(-0.5 * s * s);
    }
}
