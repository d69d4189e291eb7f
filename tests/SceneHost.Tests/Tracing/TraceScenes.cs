using System;
using System.IO;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Tracing;

namespace XPrimeRay.SceneHost.Tests.Tracing;

/// <summary>Runs <c>trace</c> on a scene file written to a temporary folder (with an optional OBJ beside it, rod.obj).</summary>
internal static class TraceScenes
{
    public static TraceReport TraceIn(string scene, Double3 from, Double3 direction, string? obj = null)
    {
        string dir = Path.Combine(Path.GetTempPath(), $"xprimeray-trace-{Environment.ProcessId}-{Guid.NewGuid():N}");
        Directory.CreateDirectory(dir);
        try
        {
            if (obj is not null) File.WriteAllText(Path.Combine(dir, "rod.obj"), obj);
            string path = Path.Combine(dir, "scene.json");
            File.WriteAllText(path, scene);
            return SingleRayTracer.Trace(new TraceRequest { ScenePath = path, From = from, Direction = direction });
        }
        finally { Directory.Delete(dir, true); }
    }
}
