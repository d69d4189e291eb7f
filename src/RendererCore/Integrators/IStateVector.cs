namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// A fixed-size ODE state that integrators can combine without knowing its layout. Implemented by
/// small structs so that generic integrator code is specialised by the JIT (and by ILGPU) with no
/// boxing or virtual dispatch. A state is split into a "position" part and a "momentum" part so that
/// partitioned methods (Störmer–Verlet) can kick and drift.
/// </summary>
public interface IStateVector<TSelf> where TSelf : struct, IStateVector<TSelf>
{
    /// <summary>this + h·d.</summary>
    TSelf AddScaled(in TSelf d, double h);

    /// <summary>Copy with the momentum components zeroed (keeps the position part, e.g. x and s).</summary>
    TSelf PositionPart();

    /// <summary>Copy with the position components zeroed (keeps the momentum part, e.g. p).</summary>
    TSelf MomentumPart();

    /// <summary>
    /// Scaled max-norm of a local error estimate: max_i |err_i| / (absTol + relTol·max(|this_i|, |other_i|)).
    /// A value ≤ 1 means the step meets the tolerance.
    /// </summary>
    double ErrorNorm(in TSelf error, in TSelf other, double absTol, double relTol);

    /// <summary>
    /// True when <paramref name="other"/> has the same bits in every component: whether an integrator may reuse the
    /// stages it cached for that state (first-same-as-last). Per state type so that GPU kernels, which have no spans,
    /// can compare too.
    /// </summary>
    bool SameBits(in TSelf other);
}
