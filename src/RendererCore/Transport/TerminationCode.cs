namespace XPrimeRay.RendererCore.Transport;

/// <summary>Why a ray stopped. Values are stable: they are written to the termination AOV.</summary>
public enum TerminationCode : byte
{
    /// <summary>Left the scene (beyond the escape radius, or no field and no geometry ahead).</summary>
    Escaped = 0,
    /// <summary>Hit scene geometry.</summary>
    Hit = 1,
    /// <summary>Ran out of integration steps.</summary>
    MaxSteps = 2,
    /// <summary>Non-finite state or n ≤ 0.</summary>
    NumericalFailure = 3,
    /// <summary>Reserved for relativistic transport: crossed a horizon.</summary>
    Horizon = 4,
    /// <summary>The segment consumer asked the transport to stop (e.g. a segment budget).</summary>
    Stopped = 5,
    /// <summary>The camera has no ray for the film point (outside a fisheye's image circle): no light.</summary>
    NoRay = 6,
    /// <summary>A branch of a path through mirrors and dielectrics reached the render's path depth limit (it adds no light).</summary>
    PathDepth = 7,
    /// <summary>Passed more wormhole throats than the ray's crossing budget allows (a loop of mouths: a hall of mirrors).</summary>
    CrossingBudget = 8,
    /// <summary>
    /// Passed a wormhole throat and left the far mouth in a render with throat compositing (<c>atlas.compositing</c> "film"):
    /// its colour is the far mouth's pre-rendered film in its exit direction, not a continued ray.
    /// </summary>
    Composited = 9,
}
