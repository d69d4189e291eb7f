namespace XPrimeRay.RendererCore.Integrators;

/// <summary>Exact state equality expressed through the <see cref="IStateVector{TSelf}"/> operations only.</summary>
internal static class StateComparison
{
    /// <summary>
    /// True when every component of a and b is equal. For finite doubles a − b is exactly zero iff a = b,
    /// and with absTol = 1, relTol = 0 the error norm is the plain max-norm of that difference; a NaN or
    /// infinity makes the norm NaN and the answer false, which only costs a recomputation.
    /// </summary>
    public static bool AreEqual<TState>(in TState a, in TState b) where TState : struct, IStateVector<TState>
    {
        TState difference = a.AddScaled(in b, -1.0);
        return a.ErrorNorm(in difference, in b, 1.0, 0.0) == 0.0;
    }
}
