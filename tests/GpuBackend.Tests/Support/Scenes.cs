using System;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.GpuBackend.Tests.Support;

/// <summary>The bundled scenes (copied next to the tests), loaded and shrunk for CPU-accelerator runs.</summary>
public static class Scenes
{
    public static string Folder => Path.Combine(AppContext.BaseDirectory, "scenes");

    public static string[] Names() =>
        Directory.GetFiles(Folder, "*.json").Select(Path.GetFileNameWithoutExtension).OrderBy(n => n, StringComparer.Ordinal).ToArray()!;

    public static SceneDescription Load(string name, int width, int height, int spp = 1)
    {
        SceneDescription s = SceneFileLoader.Load(Path.Combine(Folder, name + ".json"));
        return s with { Camera = s.Camera with { Width = width, Height = height, SamplesPerPixel = spp } };
    }
}
