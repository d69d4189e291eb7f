namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Fallback interpolant for methods without a continuous extension: the quadratic through y0 and y1
/// whose slope at theta = 0 is the exactly known f(y0). It needs no extra derivative evaluation and
/// its local error is O(h³), versus O(h²) for a straight line.
/// </summary>
internal static class StartSlopeInterpolation
{
    /// <summary>y0 + θ·h·f0 + θ²·(y1 − y0 − h·f0); exact endpoints at θ = 0 and θ = 1.</summary>
    public static TState Evaluate<TState>(in TState y0, in TState f0, in TState y1, double h, double theta)
        where TState : struct, IStateVector<TState>
    {
        if (theta <= 0.0) return y0;
        if (theta >= 1.0) return y1;
        TState curvature = y1.AddScaled(in y0, -1.0).AddScaled(in f0, -h);
        return y0.AddScaled(in f0, theta * h).AddScaled(in curvature, theta * theta);
    }
}
