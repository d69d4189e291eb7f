using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>light.points and a dielectric's "interior": read as written, and each misuse one error at its token.</summary>
public class SceneFileOpticsKeysTests
{
    private const string Head = "{ \"format\": \"xprimeray-scene/1\", ";

    [Fact]
    public void PointLightsAndAnInteriorFieldAreRead()
    {
        SceneDescription d = Load(Head + """
            "fields": [ { "name": "core", "curve": "Linear", "a": 1, "b": 0, "amplitude": 0.4, "rOuter": 2 } ],
            "materials": { "lens": { "type": "dielectric", "interior": "core" } },
            "light": { "intensity": 0, "points": [ { "position": [1, 2, 3], "intensity": 5, "color": [1, 0.5, 0.25] }, { "position": [0, 4, 0], "range": 6, "decay": 1 } ] } }
            """);
        Assert.Equal("fields/core", d.Materials.Single(m => m.Name == "lens").InteriorField);
        Assert.Equal(0, d.Light.Intensity);
        Assert.Equal(2, d.Light.Points.Count);
        Assert.Equal(new PointLightDesc { Position = new Double3(1, 2, 3), Intensity = 5, Color = new Double3(1, 0.5, 0.25) }, d.Light.Points[0]);
        Assert.Equal(new PointLightDesc { Position = new Double3(0, 4, 0), Range = 6, Decay = 1 }, d.Light.Points[1]);
    }

    [Theory]
    [InlineData("\"fields\": [ { \"name\": \"core\" } ], \"materials\": { \"m\": { \"type\": \"dielectric\", \"interior\": §\"cor\" } } }",
        "$.materials.m.interior", "no field is named 'cor'", "did you mean 'core'?")]
    [InlineData("\"materials\": { \"m\": { \"type\": \"dielectric\", \"interior\": §\"core\" } } }",
        "$.materials.m.interior", "no field is named 'core'", "add the field under \"fields\"")]
    [InlineData("\"fields\": [ { \"name\": \"core\" } ], \"materials\": { \"m\": { \"type\": \"dielectric\", §\"ior\": 1.4, \"interior\": \"core\" } } }",
        "$.materials.m.ior", "\"ior\" and \"interior\" both give the glass's index", "remove \"ior\"")]
    [InlineData("\"fields\": [ { \"name\": \"core\" } ], \"materials\": { \"m\": { \"type\": \"mirror\", §\"interior\": \"core\" } } }",
        "$.materials.m.interior", "\"interior\" does not apply to a mirror material", "")]
    [InlineData("\"light\": { \"points\": [ §{ \"intensity\": 2 } ] } }", "$.light.points[0]", "point light 0 has no position", "\"position\"")]
    [InlineData("\"light\": { \"points\": [ { \"position\": [0, 1, 0], \"intensity\": §-1 } ] } }", "$.light.points[0].intensity", "intensity", "")]
    [InlineData("\"light\": { \"points\": [ { \"position\": [0, 1, 0], §\"radius\": 1 } ] } }", "$.light.points[0].radius", "unknown key 'radius' in point light 0", "")]
    [InlineData("\"light\": { \"points\": [ { \"position\": [0, 1, 0], \"range\": §0 } ] } }", "$.light.points[0].range", "range", "")]
    [InlineData("\"light\": { \"points\": [ { \"position\": [0, 1, 0], \"decay\": §-2 } ] } }", "$.light.points[0].decay", "decay", "")]
    public void MisuseIsOneErrorAtItsToken(string marked, string path, string problem, string fix)
    {
        var e = ExpectSingleError(Head + marked, path, problem);
        Assert.Contains(fix, e.Fix);
    }
}
