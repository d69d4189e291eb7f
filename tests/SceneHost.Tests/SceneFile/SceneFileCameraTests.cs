using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>camera.model, the settings each model owns, and the film's filter and adaptive sampling.</summary>
public class SceneFileCameraTests
{
    [Fact]
    public void ModelsAndTheirSettingsLoad()
    {
        SceneDescription s = Load(Header + """
            "camera": { "position": [0, 0, 5], "lookAt": [0, 0, 0], "model": "ThinLens", "aperture": 0.2, "fovY": 30,
                        "samplesPerPixel": 32, "filter": { "type": "Mitchell" }, "adaptive": { "minSamples": 8, "noiseTarget": 0.005 } } }
            """);
        CameraDesc c = s.Camera;
        Assert.Equal(CameraModelKind.ThinLens, c.Model);
        Assert.Equal(0.2, c.Aperture);
        Assert.Null(c.FocusDistance);
        Assert.Equal(5, FilmCamera.FocusDistance(c)!.Value, 12); // focuses at the lookAt point
        Assert.Equal(new PixelFilter(FilterKind.Mitchell, 2), c.Filter);
        Assert.Equal(new AdaptiveSampling(8, 0.005), c.Adaptive);

        CameraDesc fisheye = Load(Header + "\"camera\": { \"model\": \"fisheyeEquisolid\", \"fovY\": 360 } }").Camera;
        Assert.Equal((CameraModelKind.FisheyeEquisolid, 360.0), (fisheye.Model, fisheye.FovYDegrees));
        CameraDesc ortho = Load(Header + "\"camera\": { \"model\": \"orthographic\", \"viewHeight\": 3 } }").Camera;
        Assert.Equal(3, ortho.ViewHeight);
    }

    [Theory]
    [InlineData("\"camera\": { \"model\": §\"fisheye\" } }", "$.camera.model", "unknown camera model 'fisheye'", "fisheyeEquidistant")]
    [InlineData("\"camera\": { \"model\": \"pinhole\", §\"aperture\": 0.1 } }", "$.camera.aperture", "'aperture' does not apply to the pinhole camera", "thinLens")]
    [InlineData("\"camera\": { \"model\": \"equirectangular\", §\"fovY\": 90 } }", "$.camera.fovY", "'fovY' does not apply to the equirectangular camera", "pinhole")]
    [InlineData("\"camera\": { §\"viewHeight\": 2 } }", "$.camera.viewHeight", "'viewHeight' does not apply to the pinhole camera", "orthographic")]
    [InlineData("\"camera\": { \"model\": \"fisheyeEquidistant\", \"fovY\": §400 } }", "$.camera.fovY", "a fisheye's fovY must lie in (0, 360]", "180")]
    [InlineData("\"camera\": { \"fovY\": §200 } }", "$.camera.fovY", "strictly between 0 and 180", "")]
    [InlineData("\"camera\": { \"position\": [0, 0, 1], \"rotation\": [0, 0, 0], \"model\": §\"thinLens\" } }", "$.camera.model", "needs a focus distance", "camera.focusDistance")]
    [InlineData("\"camera\": { \"model\": §\"orthographic\" } }", "$.camera.model", "needs its window height", "camera.viewHeight")]
    [InlineData("\"camera\": { \"filter\": { \"type\": §\"lanczos\" } } }", "$.camera.filter.type", "unknown filter type 'lanczos'", "mitchell")]
    [InlineData("\"camera\": { \"filter\": { \"radius\": §20 } } }", "$.camera.filter.radius", "wider than 8", "")]
    [InlineData("\"camera\": { \"samplesPerPixel\": 4, \"adaptive\": §{ \"minSamples\": 16 } } }", "$.camera.adaptive", "exceeds samplesPerPixel", "raise samplesPerPixel")]
    [InlineData("\"camera\": { \"samplesPerPixel\": 64, \"adaptive\": { \"noiseTarget\": §2 } } }", "$.camera.adaptive.noiseTarget", "stops every pixel at once", "0.01")]
    public void CameraMistakesAreReportedWhereTheyAre(string body, string jsonPath, string problem, string fix)
    {
        SceneFileError error = ExpectSingleError(Header + body, jsonPath, problem);
        Assert.Contains(fix, error.Fix);
    }
}
