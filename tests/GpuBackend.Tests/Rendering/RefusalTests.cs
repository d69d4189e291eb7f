using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Rendering;

/// <summary>What the GPU backend cannot render exactly as the CPU does is refused, naming the feature.</summary>
[Collection(DeviceCollection.Name)]
public sealed class RefusalTests(SharedDevice shared)
{
    [Theory]
    [InlineData("sphere-expression", "has an Expression curve")]
    [InlineData("analytic-bend", "render.transport AnalyticBend")]
    public void UnsupportedBundledScenesNameWhatIsMissing(string scene, string reason) =>
        Assert.Contains(reason, Refused(Scenes.Load(scene, 8, 8)));

    [Fact]
    public void CameraModelsFiltersAndAdaptiveSamplingOtherThanTheKernelsAreRefused()
    {
        SceneDescription s = Scenes.Load("kerr-disk", 8, 8);
        Assert.Contains("camera.model Equirectangular has no GPU kernel",
            Refused(s with { Camera = s.Camera with { Model = CameraModelKind.Equirectangular } }));
        Assert.Contains("camera.filter Gaussian",
            Refused(s with { Camera = s.Camera with { SamplesPerPixel = 4, Filter = new PixelFilter(FilterKind.Gaussian, 1.5) } }));
        Assert.Contains("adaptive sampling",
            Refused(s with { Camera = s.Camera with { SamplesPerPixel = 8, Adaptive = new AdaptiveSampling(4, 0.02) } }));
    }

    /// <summary>In every tier: a GRIN or Gordon scene's host shading could trace bundles, and once took them unasked.</summary>
    [Theory]
    [InlineData("kerr-disk")]
    [InlineData("luneburg")]
    [InlineData("gordon-flow")]
    public void RayFootprintsAreRefusedWhenAskedFor(string name)
    {
        SceneDescription s = Scenes.Load(name, 8, 8);
        Assert.Contains("render.footprints", Refused(s with { Render = s.Render with { Footprints = true } }));
    }

    [Fact]
    public void ExpressionMetricsAreRefusedWithTheReason()
    {
        SceneDescription s = Scenes.Load("kerr-disk", 8, 8);
        s = s with { Metric = s.Metric! with { Kind = MetricKind.Expression } };
        Assert.Contains("Expression metrics evaluate an interpreted expression tree", Refused(s));
    }

    [Fact]
    public void TheCachedFieldGridIsRefused()
    {
        SceneDescription s = Scenes.Load("sphere-linear", 8, 8);
        Assert.Contains("render.useFieldGrid", Refused(s with { Render = s.Render with { UseFieldGrid = true } }));
    }

    [Fact]
    public void GordonMediaWithAnExpressionVelocityOrTheFieldGridAreRefused()
    {
        SceneDescription s = Scenes.Load("gordon-flow", 8, 8);
        FieldSourceDesc lens = s.Fields[0];
        var formula = lens with { Velocity = new MediumVelocityDesc { Kind = MediumVelocityKind.Expression, Components = ["-0.6*z", "0", "0.6*x"] } };
        string message = Refused(s with { Fields = [formula] });
        Assert.Contains("velocity.kind Expression", message);
        Assert.Contains("use velocity.kind Uniform, RigidRotation or Vortex", message);
        Assert.Contains("render.useFieldGrid", Refused(s with { Render = s.Render with { UseFieldGrid = true } }));
    }

    [Fact]
    public void ACameraInsideTheMediaOnAMetricIsRefused()
    {
        SceneDescription s = Scenes.Load("kerr-lens", 8, 8);
        FieldSourceDesc lens = s.Fields[0];
        string message = Refused(s with { Fields = [lens with { WorldFromLocal = Affine3.Translation(s.Camera.WorldFromCamera.T) }] });
        Assert.Contains("is inside the box of the media on the metric (fields fields/lens)", message);
        Assert.Contains("move the camera out of the media's box", message);
    }

    [Fact]
    public void AnUnsupportedIntegratorIsRefused()
    {
        SceneDescription s = Scenes.Load("kerr-disk", 8, 8);
        s = s with { Metric = s.Metric! with { Integrator = IntegratorKind.Euler } };
        Assert.Contains("metric.integrator Euler has no GPU kernel", Refused(s));
    }

    [Fact]
    public void TheDebugOverlayIsRefused()
    {
        var options = new RenderOptions { Overlay = new DebugOverlayBus([(1, 1)]) };
        var e = Assert.Throws<ConfigRefusedException>(() => shared.Backend.RenderFrame(Scenes.Load("kerr-disk", 8, 8), options, new RenderStats()));
        Assert.Contains("debug overlay", e.Message);
    }

    private string Refused(SceneDescription scene) =>
        Assert.Throws<ConfigRefusedException>(() => shared.Backend.RenderFrame(scene, new RenderOptions(), new RenderStats())).Message;
}
