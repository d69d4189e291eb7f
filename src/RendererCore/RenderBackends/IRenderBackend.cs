using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;

namespace XPrimeRay.RendererCore.RenderBackends;

/// <summary>A way of turning a scene into a film (charter §11).</summary>
public interface IRenderBackend
{
    BackendMode Mode { get; }

    /// <summary>Renders one frame; a cancelled frame returns the rows finished so far.</summary>
    FilmBuffer RenderFrame(SceneDescription scene, RenderOptions options, RenderStats stats);
}
