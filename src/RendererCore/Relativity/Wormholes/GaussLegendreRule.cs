using System;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>Gauss–Legendre nodes and weights on [−1, 1], by Newton's method on the Legendre polynomial (Golub–Welsch's results to rounding).</summary>
internal static class GaussLegendreRule
{
    public static void Fill(Span<double> nodes, Span<double> weights)
    {
        int n = nodes.Length;
        for (int i = 0; i < n; i++)
        {
            double x = Math.Cos(Math.PI * (i + 0.75) / (n + 0.5)), derivative = 1;
            for (int iteration = 0; iteration < 100; iteration++)
            {
                double p0 = 1, p1 = x;
                for (int k = 2; k <= n; k++) { double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k; p0 = p1; p1 = p2; }
                derivative = n * (x * p1 - p0) / (x * x - 1);
                double step = p1 / derivative;
                x -= step;
                if (Math.Abs(step) < 1e-16) break;
            }
            nodes[i] = x;
            weights[i] = 2 / ((1 - x * x) * derivative * derivative);
        }
    }
}
