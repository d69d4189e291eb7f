using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.SceneFile;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Gordon;

public class GordonSceneFileTests
{
    [Fact]
    public void VelocityAndTransportModelLoad()
    {
        SceneDescription s = SceneFileTestSupport.Load("""
        {
          "format": "xprimeray-scene/1",
          "fields": [
            { "name": "tube", "velocity": { "kind": "Uniform", "v": [0.5, 0, 0] } },
            { "name": "swirl", "allowSubluminalIndex": true,
              "velocity": { "kind": "Vortex", "circulation": 0.3, "coreRadius": 0.2, "axis": [0, 1, 0], "center": [1, 2, 3] } },
            { "name": "flow", "velocity": { "kind": "Expression", "components": ["0.1*y", "-0.1*x", 0] } }
          ],
          "render": { "transportModel": "GordonGeodesic" }
        }
        """);
        Assert.Equal(TransportModel.GordonGeodesic, s.Render.TransportModel);
        Assert.Equal(new Double3(0.5, 0, 0), s.Fields[0].Velocity!.Velocity);
        Assert.False(s.Fields[0].AllowSubluminalIndex);
        MediumVelocityDesc vortex = s.Fields[1].Velocity!;
        Assert.Equal(MediumVelocityKind.Vortex, vortex.Kind);
        Assert.Equal(new Double3(1, 2, 3), vortex.Center);
        Assert.Equal(0.2, vortex.CoreRadius);
        Assert.True(s.Fields[1].AllowSubluminalIndex);
        Assert.Equal(["0.1*y", "-0.1*x", "0"], s.Fields[2].Velocity!.Components!);
        Assert.Null(SceneFileTestSupport.Load("""{ "format": "xprimeray-scene/1", "fields": [ {} ] }""").Fields[0].Velocity);
    }

    [Fact]
    public void SuperluminalUniformVelocityIsALoadError()
    {
        SceneFileException e = SceneFileTestSupport.Fail("""
        { "format": "xprimeray-scene/1", "fields": [ { "velocity": { "v": [0.8, 0.7, 0] } } ] }
        """);
        Assert.Contains("below c", e.Message);
    }

    [Fact]
    public void ExpressionVelocityNeedsThreeFormulas()
    {
        SceneFileException e = SceneFileTestSupport.Fail("""
        { "format": "xprimeray-scene/1", "fields": [ { "velocity": { "kind": "Expression", "components": ["0", "0"] } } ] }
        """);
        Assert.Contains("not 3", e.Message);
    }
}
