using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// How Pass-2 treats a scene's segments (docs/GEOMETRY.md): curved-hit refinement with τ = RefineRelativeTolerance ×
/// SceneScale, on when τ is positive, the transport can re-trace and the SoftGate budgets are not zero; and whether the
/// scene has any geometry at all (a black hole with only its disk and sky: then no segment is tested).
/// </summary>
/// <remarks><c>GeometryUniverses</c>: segments of universes 0 … GeometryUniverses − 1 are tested (1: the scene's own; an atlas tests all of its universes).</remarks>
public readonly record struct RefinePolicy(double Tau, bool Enabled, int PixelBudget, int FrameBudgetPerPixel, bool AnyGeometry = true, int GeometryUniverses = 1)
{
    public static RefinePolicy Of(SceneSnapshot snapshot, bool canRetrace)
    {
        double tau = snapshot.Render.RefineRelativeTolerance * snapshot.SceneScale;
        int pixel = snapshot.Render.RefinePixelBudget, frame = snapshot.Render.RefineFrameBudgetPerPixel;
        bool refine = tau > 0 && canRetrace && pixel > 0 && frame > 0;
        if (snapshot.Atlas is { } atlas)
        {
            bool any = false;
            for (int u = 0; u < atlas.UniverseCount; u++) any |= atlas.Universe(snapshot, u).Instances.Count > 0;
            return new RefinePolicy(tau, refine, pixel, frame, any, atlas.UniverseCount);
        }
        return new RefinePolicy(tau, refine, pixel, frame, snapshot.Instances.Count > 0);
    }

    /// <summary>The budgets of a single traced ray: its pixel's (no row shares it).</summary>
    public RefineTally SingleRay => new() { RowLeft = PixelBudget, PixelLeft = PixelBudget };
}
