using System;
using System.IO;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Animation;

/// <summary>
/// An observer on an orbit, animated: the camera's orbital phase through an orbit track and the circular observer's
/// orbit radius through <c>metric.observer.orbitRadius</c>, loaded at a frame and compared with the closed forms.
/// </summary>
public class AnimatedObserverTests
{
    private static string Scene() => File.ReadAllText(BundledScenes.Scene("gargantua-orbit")).TrimEnd()[..^1].TrimEnd() + """
        ,
          "animation": {
            "frames": [0, 30],
            "tracks": [
              { "target": "camera.position", "interpolation": "orbit",
                "keys": [ { "frame": 0, "value": [6.03, 0, 0.5] }, { "frame": 30, "value": [0, 6.03, 0.5] } ] },
              { "target": "metric.observer.orbitRadius", "keys": [ { "frame": 0, "value": 6.03 }, { "frame": 30, "value": 9.03 } ] }
            ]
          }
        }
        """;

    [Theory]
    [InlineData(0)]
    [InlineData(7)]
    [InlineData(30)]
    public void PhaseAndRadiusFollowTheirTracks(int frame)
    {
        SceneDescription s = SceneFileLoader.LoadFromString(Scene(), "orbit.json", BundledScenes.Folder, new SceneLoadOptions { Frame = frame });
        double u = frame / 30.0, rho = 6.03, phi = u * Math.PI / 2;
        // Orbit keys at one distance r = √(6.03² + 0.5²) and polar angle: the path keeps both and turns φ linearly.
        Double3 position = s.Camera.WorldFromCamera.TransformPoint(Double3.Zero);
        Assert.InRange(position.X - rho * Math.Cos(phi), -1e-12, 1e-12);
        Assert.InRange(position.Y - rho * Math.Sin(phi), -1e-12, 1e-12);
        Assert.InRange(position.Z - 0.5, -1e-12, 1e-12);
        Assert.InRange(s.Metric!.OrbitRadius - (6.03 + 3 * u), -1e-14, 1e-14);
    }

    [Fact]
    public void AStillLoadSeesTheFirstFrame()
    {
        SceneDescription s = SceneFileLoader.LoadFromString(Scene(), "orbit.json", BundledScenes.Folder);
        Assert.Equal(6.03, s.Metric!.OrbitRadius);
    }
}
