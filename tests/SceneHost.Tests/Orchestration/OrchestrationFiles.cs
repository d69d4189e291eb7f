using System.IO;
using XPrimeRay.SceneHost.Tests.Output;

namespace XPrimeRay.SceneHost.Tests.Orchestration;

/// <summary>A tiny scene file (32×18) in a fresh temp directory for headless and CLI tests.</summary>
internal static class OrchestrationFiles
{
    public const int Width = 32, Height = 18;
    public static readonly double[] CameraPosition = [0, 0.5, 4];

    public static string WriteScene(TempDirectory dir, int spp) =>
        Write(dir, "scene.json", $$"""
        { "format": "xprimeray-scene/1", "name": "tiny",
          "camera": { "position": [0, 0.5, 4], "lookAt": [0, 0.4, 0], "fovY": 50, "resolution": [{{Width}}, {{Height}}], "samplesPerPixel": {{spp}} },
          "fields": [ { "name": "lens", "profile": "Luneburg", "rOuter": 0.8, "transform": { "position": [0, 0.5, 1] } } ],
          "materials": { "floor": { "baseColor": [0.8, 0.8, 0.8], "checker": { "color": [0.1, 0.1, 0.1], "scale": 0.25 } }, "red": { "baseColor": [0.8, 0.1, 0.1] } },
          "objects": [
            { "name": "floor", "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor" },
            { "name": "ball", "type": "sphere", "center": [0.5, 0.4, -1], "radius": 0.4, "material": "red" }
          ],
          "render": { "stepPolicy": { "stepLength": 0.05 }, "seed": 7 }
        }
        """);

    private static string Write(TempDirectory dir, string name, string text)
    {
        string path = dir.File(name);
        File.WriteAllText(path, text);
        return path;
    }
}
