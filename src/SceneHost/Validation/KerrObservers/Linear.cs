using System;

namespace XPrimeRay.SceneHost.Validation.KerrObservers;

/// <summary>Small dense linear algebra for the oracles (4 × 4 systems).</summary>
internal static class Linear
{
    /// <summary>Solves A x = b by Gaussian elimination with partial pivoting.</summary>
    public static double[] Solve(double[,] a, double[] b)
    {
        int n = b.Length;
        double[,] m = new double[n, n + 1];
        for (int i = 0; i < n; i++) { for (int k = 0; k < n; k++) m[i, k] = a[i, k]; m[i, n] = b[i]; }
        for (int c = 0; c < n; c++)
        {
            int p = c;
            for (int i = c + 1; i < n; i++) if (Math.Abs(m[i, c]) > Math.Abs(m[p, c])) p = i;
            for (int k = 0; k <= n; k++) (m[c, k], m[p, k]) = (m[p, k], m[c, k]);
            for (int i = 0; i < n; i++)
            {
                if (i == c) continue;
                double f = m[i, c] / m[c, c];
                for (int k = c; k <= n; k++) m[i, k] -= f * m[c, k];
            }
        }
        double[] x = new double[n];
        for (int i = 0; i < n; i++) x[i] = m[i, n] / m[i, i];
        return x;
    }

    /// <summary>Minkowski product η(u, v), η = diag(−1, 1, 1, 1).</summary>
    public static double Eta(double[] u, double[] v) => -u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + u[3] * v[3];
}
