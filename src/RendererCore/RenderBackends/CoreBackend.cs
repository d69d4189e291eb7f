using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Telemetry;

namespace XPrimeRay.RendererCore.RenderBackends;

/// <summary>Internal geometry, everything parallel: snapshot stages and bands as one task graph.</summary>
public sealed class CoreBackend : IRenderBackend
{
    public BackendMode Mode => BackendMode.Core;

    public FilmBuffer RenderFrame(SceneDescription scene, RenderOptions options, RenderStats stats) =>
        FrameTaskGraph.Render(scene, options with { SerialPass2 = false }, stats).Film!;
}
