namespace XPrimeRay.RendererCore.Accel;

/// <summary>
/// Receives the items reported by an <see cref="AabbBvh"/> query. Implement it on a struct and pass it
/// by <c>ref</c> so the call is devirtualised and inlined (no per-item interface dispatch).
/// </summary>
public interface IBvhVisitor
{
    /// <summary>Called once per matching item. Return false to stop the query early.</summary>
    bool Visit(int itemIndex);
}
