namespace XPrimeRay.RendererCore.Film;

/// <summary>Where rays spawned at mirror and dielectric surfaces start (shared by the renderer and <c>trace</c>).</summary>
public static class SpawnedRays
{
    /// <summary>
    /// Spawned rays start this far off the surface (relative to 1 + |x|∞, world units), on the side they leave into:
    /// 100× the primitives' self-intersection band (<see cref="Geometry.Primitives.PrimitiveEpsilon.Relative"/>).
    /// </summary>
    public const double Offset = 1e-7;
}
