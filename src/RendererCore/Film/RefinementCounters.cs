using System;
using System.Threading;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// Telemetry of curved-hit refinement for one frame (docs/GEOMETRY.md), kept per row so each row's worker writes
/// only its own slots: totals do not depend on threads or band sizes.
/// </summary>
public sealed class RefinementCounters
{
    private readonly long[] _refined, _fallbacks, _unresolved, _subChords, _retraceSteps;

    internal RefinementCounters(int rows)
    {
        _refined = new long[rows]; _fallbacks = new long[rows]; _unresolved = new long[rows];
        _subChords = new long[rows]; _retraceSteps = new long[rows];
    }

    /// <summary>Segments whose capsule touched a surface and whose path was re-integrated.</summary>
    public long Refined => Sum(_refined);
    /// <summary>Segments that needed refinement but met an exhausted budget (SoftGate): the chord result was used.</summary>
    public long BudgetFallbacks => Sum(_fallbacks);
    /// <summary>Pieces still above τ at the depth limit, tested by their chord (the guarantee does not cover them).</summary>
    public long Unresolved => Sum(_unresolved);
    /// <summary>Sub-chords tested during refinement.</summary>
    public long SubChords => Sum(_subChords);
    /// <summary>Integration steps spent re-tracing.</summary>
    public long RetraceSteps => Sum(_retraceSteps);

    internal void ResetRow(int y) { _refined[y] = _fallbacks[y] = _unresolved[y] = _subChords[y] = _retraceSteps[y] = 0; }

    internal long RefinedInRow(int y) => _refined[y];

    internal void AddRow(int y, long refined, long fallbacks, long unresolved, long subChords, long retraceSteps)
    {
        _refined[y] += refined; _fallbacks[y] += fallbacks; _unresolved[y] += unresolved;
        _subChords[y] += subChords; _retraceSteps[y] += retraceSteps;
    }

    private static long Sum(long[] a)
    {
        Interlocked.MemoryBarrier();
        long s = 0;
        foreach (long v in a) s += v;
        return s;
    }
}
