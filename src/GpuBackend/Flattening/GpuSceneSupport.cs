using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Flattening;

/// <summary>
/// What the GPU backend renders, checked before any work: a scene it cannot render exactly as the CPU would is refused
/// with what is unsupported and what to do instead (a setting that does not apply is an error, never ignored). Metric scenes
/// without geometry run whole on the device; metric scenes with geometry, GRIN (Tier-0) scenes with analytic fields and
/// Gordon media (flat: transportModel GordonGeodesic; curved: fields on a metric; analytic fields and velocities) run Pass-1
/// and Pass-2 there, with the CPU's own Pass-2 for the rays that need curved-hit refinement and the CPU's shading (every
/// material) on the host.
/// </summary>
public static class GpuSceneSupport
{
    private const string UseCore = "render it with --backend core";

    /// <summary>The checks a scene description answers (made before the snapshot is built, so refusals cost nothing).</summary>
    /// <exception cref="ConfigRefusedException">The scene or options use something the GPU kernels do not implement.</exception>
    public static void Check(SceneDescription scene, RenderOptions options)
    {
        if (scene.Atlas is not null)
            throw Refuse($"scene '{scene.Name}' is an atlas of universes joined by wormhole mouths, which the gpu backend does not trace");
        if (scene.Camera.Model != CameraModelKind.Pinhole)
            throw Refuse($"camera.model {scene.Camera.Model} has no GPU kernel (the gpu backend renders the pinhole camera)");
        if (scene.Camera.SamplesPerPixel > 1 && scene.Camera.Filter != PixelFilter.Box)
            throw Refuse($"camera.filter {scene.Camera.Filter.Kind} (radius {scene.Camera.Filter.Radius}) has no GPU kernel (the gpu backend samples through the box filter of radius 0.5)");
        if (scene.Camera.Adaptive.Enabled)
            throw Refuse("adaptive sampling (camera.adaptive, --quality final) stops pixels on the CPU's running variance, which the gpu backend does not keep");
        if (scene.Render.Footprints == true)
            throw Refuse("render.footprints (ray bundles filtering the sky and surfaces and splatting stars with their magnification) has no GPU kernel; "
                + "the gpu backend reads textures, checkers and the sky along each ray's centre, as with render.footprints false");
        if (scene.Metric is not { } metric)
        {
            CheckGrin(scene);
            if (options.Overlay is not null)
                throw Refuse("the debug overlay (--debug-pixel, --overlay) records segment chains on the CPU");
            return;
        }
        if (!IsSupported(metric.Kind))
            throw Refuse($"metric.type {metric.Kind} has no GPU kernel (supported: Kerr, Schwarzschild, KerrBL, Minkowski, Ellis, Interstellar)" +
                (metric.Kind == MetricKind.Expression ? "; Expression metrics evaluate an interpreted expression tree (classes), which kernels cannot run" : ""));
        if (metric.Integrator is not (IntegratorKind.DOPRI5 or IntegratorKind.RK4 or IntegratorKind.RKF45))
            throw Refuse($"metric.integrator {metric.Integrator} has no GPU kernel (use DOPRI5, RK4 or RKF45)");
        if (options.Overlay is not null)
            throw Refuse("the debug overlay (--debug-pixel, --overlay) records segment chains on the CPU");
    }

    /// <summary>A scene without a metric: the Tier-0 GRIN transport through analytic fields (Pass-1 and Pass-2 on the device).</summary>
    private static void CheckGrin(SceneDescription scene)
    {
        RenderSettingsDesc r = scene.Render;
        if (r.Transport == TransportMode.AnalyticBend)
            throw Refuse("render.transport AnalyticBend (the parametric bend preview) has no GPU kernel (the gpu backend integrates the GRIN ray equation)");
        if (r.TransportModel == TransportModel.GordonGeodesic)
            foreach (FieldSourceDesc f in scene.Fields)
                if (f.Velocity?.Kind == MediumVelocityKind.Expression && (f.Flags & FieldFlags.Disabled) == 0)
                    throw Refuse($"field '{f.Path}' has an Expression velocity (velocity.kind Expression), interpreted formulas (classes) that GPU kernels cannot run; " +
                        "use velocity.kind Uniform, RigidRotation or Vortex");
        if (r.UseFieldGrid)
            throw Refuse("render.useFieldGrid (the cached CachedFieldGrid of n) has no GPU kernel (the gpu backend evaluates the analytic fields); remove useFieldGrid");
        foreach (FieldSourceDesc f in scene.Fields)
            if (f.Curve == FieldCurveType.Expression)
                throw Refuse($"field '{f.Path}' has an Expression curve, an interpreted expression tree (classes) that GPU kernels cannot run; " +
                    "use one of the analytic curves or lens profiles");
    }

    /// <summary>The checks that need the built snapshot.</summary>
    /// <exception cref="ConfigRefusedException">The snapshot uses something the GPU kernels do not implement.</exception>
    public static void Check(SceneSnapshot snapshot)
    {
        bool media = snapshot.Metric is not null && TransportSelector.HasMedia(snapshot);
        if (snapshot.Metric is null || media)
            for (int i = 0; i < snapshot.Fields.Count; i++)
                if (snapshot.Fields.Curve[i] == FieldCurveType.Expression && (snapshot.Fields.Flags[i] & FieldFlags.Disabled) == 0)
                    throw Refuse($"field '{snapshot.Fields.Paths[i]}' has an Expression curve, an interpreted expression tree (classes) that GPU kernels cannot run; " +
                        "use one of the analytic curves or lens profiles");
        if (!media) return;
        // GRIN media on the metric: a curved Gordon medium (Pass-1 and Pass-2 kernels over device tables of the medium).
        if (snapshot.FieldGrid is not null)
            throw Refuse("render.useFieldGrid (the cached CachedFieldGrid of n) has no GPU kernel for media on a metric (the gpu backend evaluates the analytic fields); remove useFieldGrid");
        foreach (FieldSourceDesc f in snapshot.FieldSources)
            if (f.Velocity?.Kind == MediumVelocityKind.Expression && (f.Flags & FieldFlags.Disabled) == 0)
                throw Refuse($"field '{f.Path}' has an Expression velocity (velocity.kind Expression), interpreted formulas (classes) that GPU kernels cannot run; " +
                    "use velocity.kind Uniform, RigidRotation or Vortex");
    }

    private static bool IsSupported(MetricKind kind) =>
        kind is MetricKind.Kerr or MetricKind.Schwarzschild or MetricKind.KerrBL or MetricKind.Minkowski or MetricKind.Ellis or MetricKind.Interstellar;

    private static ConfigRefusedException Refuse(string what) => new($"gpu backend: {what}; {UseCore}.");
}
