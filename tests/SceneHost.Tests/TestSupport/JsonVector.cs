using System.Text.Json;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>Reads the CLI's [x, y, z] JSON arrays.</summary>
internal static class JsonVector
{
    public static Double3 Get(JsonElement parent, string name)
    {
        JsonElement a = parent.GetProperty(name);
        Assert.Equal(JsonValueKind.Array, a.ValueKind);
        Assert.Equal(3, a.GetArrayLength());
        return new Double3(a[0].GetDouble(), a[1].GetDouble(), a[2].GetDouble());
    }
}
