using System;
using System.IO;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

public class SceneFileMappingTests
{
    // 1e-12: a few double operations (normalise, cross, Rodrigues) on O(1)–O(10) values.
    private const double Tol = 1e-12;

    private const string FullScene = """
        {
          "format": "xprimeray-scene/1",
          "name": "full",
          "camera": { "position": [0, 1, 5], "lookAt": [0, 0, 0], "up": [0, 1, 0], "fovY": 45,
                      "resolution": [320, 200], "samplesPerPixel": 4 },
          "fields": [
            { "name": "lens", "model": "gordonmetric", "shape": "BoxVolume", "curve": "Polynomial",
              "a": 2, "b": 3, "c": 4, "rInner": 0.25, "rOuter": 1.5, "amplitude": 0.2, "profileRadius": 0.75,
              "flags": ["Disabled", "slaby"],
              "transform": { "position": [1, 2, 3], "rotation": [10, 20, 30], "scale": [1, 2, 3] } },
            { "profile": "Luneburg", "transform": { "scale": 2 } },
            { "curve": "Expression", "n": "1 + 0.5/r" }
          ],
          "materials": {
            "checker": { "baseColor": [0.9, 0.9, 0.9], "emission": [0, 0, 0.5], "checker": { "color": [0.1, 0.2, 0.3], "scale": 0.5 } },
            "red": { "baseColor": [0.8, 0.1, 0.1] }
          },
          "objects": [
            { "name": "ball", "type": "sphere", "center": [0, 1, 0], "radius": 2, "material": "checker" },
            { "type": "Box", "center": [1, 0, 0], "size": [1, 2, 3], "rotation": [0, 45, 0], "material": "red" },
            { "type": "plane", "point": [0, -1, 0], "normal": [0, 2, 0] },
            { "type": "disk", "center": [0, 3, 0], "normal": [1, 1, 0], "radius": 2, "innerRadius": 0.5,
              "material": { "baseColor": [0, 1, 0] } }
          ],
          "light": { "direction": [0, -2, 0], "color": [1, 0.9, 0.8], "intensity": 2, "ambient": 0.1 },
          "background": { "type": "celestial", "gridSpacing": 10, "gridColor": [0.1, 0.2, 0.3], "starDensity": 100, "starBrightness": 2, "intensity": 0.5 },
          "render": { "integrator": "dopri5", "transport": "AnalyticBend", "tolerance": 1e-8,
                      "stepPolicy": { "stepLength": 0.1, "minStepLength": 0.001, "maxStepLength": 1, "stepAdaptGain": 2, "lowCurvatureBoost": 8 },
                      "collisionEveryNSteps": 2, "maxSteps": 1000, "escapeRadius": 50, "seed": 18446744073709551615, "exposure": 1.5,
                      "analyticBend": { "beta": 0.1, "gamma": 2, "bendScale": 3 }, "fieldGrid": { "enabled": true, "resolution": 32 } }
        }
        """;

    [Fact]
    public void FullSceneMapsEveryKey()
    {
        SceneDescription s = Load(FullScene);
        Assert.Equal("full", s.Name);

        CameraDesc cam = s.Camera;
        Assert.Equal((45.0, 320, 200, 4), (cam.FovYDegrees, cam.Width, cam.Height, cam.SamplesPerPixel));
        Assert.Equal(new Double3(0, 1, 5), cam.WorldFromCamera.T);
        Double3 forward = cam.WorldFromCamera.TransformVector(-Double3.UnitZ);
        AssertNear(new Double3(0, -1, -5).Normalized(), forward);
        AssertOrthonormalRightHanded(cam.WorldFromCamera);
        Assert.True(cam.WorldFromCamera.Column(1).Y > 0, "camera +Y must lean towards 'up'");
        Assert.Equal(0, cam.WorldFromCamera.Column(0).Y, Tol); // no roll: right stays horizontal

        Assert.Equal(3, s.Fields.Count);
        FieldSourceDesc f = s.Fields[0];
        Assert.Equal("fields/lens", f.Path);
        Assert.Equal((MetricModel.GordonMetric, FieldShapeType.BoxVolume, FieldCurveType.Polynomial), (f.Model, f.Shape, f.Curve));
        Assert.Equal((2.0, 3.0, 4.0, 0.25, 1.5, 0.2, 0.75), (f.A, f.B, f.C, f.RInner, f.ROuter, f.Amplitude, f.ProfileRadius));
        Assert.Equal(FieldFlags.Disabled | FieldFlags.SlabY, f.Flags);
        Assert.Null(f.Expression);
        AssertNear(Affine3.FromTrs(new(1, 2, 3), new(10, 20, 30), new(1, 2, 3)), f.WorldFromLocal);

        Assert.Equal("fields/1", s.Fields[1].Path);
        Assert.Equal(FieldCurveType.Luneburg, s.Fields[1].Curve);
        AssertNear(Affine3.FromTrs(Double3.Zero, Double3.Zero, new(2, 2, 2)), s.Fields[1].WorldFromLocal);
        Assert.Equal(new FieldSourceDesc().Amplitude, s.Fields[1].Amplitude);
        Assert.Equal((FieldCurveType.Expression, "1 + 0.5/r"), (s.Fields[2].Curve, s.Fields[2].Expression));

        Assert.Equal(4, s.Materials.Count);
        Assert.Equal(["default", "checker", "red", "objects/3/material"], [s.Materials[0].Name, s.Materials[1].Name, s.Materials[2].Name, s.Materials[3].Name]);
        MaterialDesc checker = s.Materials[1];
        Assert.Equal((new Double3(0.9, 0.9, 0.9), new Double3(0, 0, 0.5)), (checker.BaseColor, checker.Emission));
        Assert.Equal((new Double3(0.1, 0.2, 0.3), 0.5), (checker.CheckerColor, checker.CheckerScale));
        Assert.Null(s.Materials[2].CheckerColor);
        Assert.Equal(new Double3(0, 1, 0), s.Materials[3].BaseColor);

        Assert.Equal(4, s.Primitives.Count);
        PrimitiveDesc ball = s.Primitives[0];
        Assert.Equal(("objects/ball", PrimitiveKind.Sphere, 1), (ball.Path, ball.Kind, ball.MaterialIndex));
        AssertNear(new Double3(2, 1, 0), ball.WorldFromLocal.TransformPoint(Double3.UnitX)); // centre + radius·x

        PrimitiveDesc box = s.Primitives[1];
        Assert.Equal(("objects/1", PrimitiveKind.Box, 2), (box.Path, box.Kind, box.MaterialIndex));
        AssertNear(Affine3.FromTrs(new(1, 0, 0), new(0, 45, 0), new(1, 2, 3)), box.WorldFromLocal);

        PrimitiveDesc plane = s.Primitives[2];
        Assert.Equal((PrimitiveKind.Plane, 0), (plane.Kind, plane.MaterialIndex));
        AssertNear(new Double3(0, -1, 0), plane.WorldFromLocal.T);
        AssertNear(Double3.UnitY, plane.WorldFromLocal.TransformVector(Double3.UnitY));
        AssertOrthonormalRightHanded(plane.WorldFromLocal);

        PrimitiveDesc disk = s.Primitives[3];
        Assert.Equal((PrimitiveKind.Disk, 3, 0.25), (disk.Kind, disk.MaterialIndex, disk.InnerRadius));
        AssertNear(new Double3(1, 1, 0).Normalized() * 2, disk.WorldFromLocal.TransformVector(Double3.UnitY));
        AssertOrthonormalRightHanded(ScaleBy(disk.WorldFromLocal, 0.5));

        AssertNear(new Double3(0, -1, 0), s.Light.Direction);
        Assert.Equal((new Double3(1, 0.9, 0.8), 2.0, 0.1), (s.Light.Color, s.Light.Intensity, s.Light.Ambient));

        BackgroundDesc bg = s.Background;
        Assert.Equal((BackgroundKind.Celestial, 10.0, 100.0, 2.0, 0.5), (bg.Kind, bg.GridSpacingDegrees, bg.StarDensity, bg.StarBrightness, bg.Intensity));
        Assert.Equal(new Double3(0.1, 0.2, 0.3), bg.GridColor);

        RenderSettingsDesc r = s.Render;
        Assert.Equal((IntegratorKind.DOPRI5, TransportMode.AnalyticBend, 1e-8), (r.Integrator, r.Transport, r.Tolerance));
        Assert.Equal((0.1, 0.001, 1.0, 2.0, 8.0), (r.StepLength, r.MinStepLength, r.MaxStepLength, r.StepAdaptGain, r.LowCurvatureBoost));
        Assert.Equal((2, 1000, 50.0, ulong.MaxValue, 1.5), (r.CollisionEveryNSteps, r.MaxSteps, r.EscapeRadius, r.Seed, r.Exposure));
        Assert.Equal((0.1, 2.0, 3.0, true, 32), (r.BendBeta, r.BendGamma, r.BendScale, r.UseFieldGrid, r.FieldGridResolution));
    }

    [Fact]
    public void MinimalSceneHasTheDescriptionDefaults()
    {
        SceneDescription s = Load("{ \"format\": \"xprimeray-scene/1\" }");
        var d = new SceneDescription();
        Assert.Equal(d.Name, s.Name);
        Assert.Equal((d.Camera.FovYDegrees, d.Camera.Width, d.Camera.Height, d.Camera.SamplesPerPixel),
            (s.Camera.FovYDegrees, s.Camera.Width, s.Camera.Height, s.Camera.SamplesPerPixel));
        AssertNear(Affine3.Identity, s.Camera.WorldFromCamera);
        Assert.Empty(s.Fields);
        Assert.Empty(s.Primitives);
        Assert.Equal("default", Assert.Single(s.Materials).Name);
        Assert.Equal(d.Light.Direction, s.Light.Direction);
        Assert.Equal((d.Background.Kind, d.Background.StarDensity), (s.Background.Kind, s.Background.StarDensity));
        Assert.Equal((d.Render.Integrator, d.Render.MaxSteps, d.Render.Tolerance), (s.Render.Integrator, s.Render.MaxSteps, s.Render.Tolerance));
    }

    [Fact]
    public void CameraRotationIsEulerXyzDegreesAtThePosition()
    {
        SceneDescription s = Load(Header + "\"camera\": { \"position\": [1, 2, 3], \"rotation\": [0, 90, 0] } }");
        // Rotating −Z by +90° about +Y gives −X (right-handed).
        AssertNear(-Double3.UnitX, s.Camera.WorldFromCamera.TransformVector(-Double3.UnitZ));
        AssertNear(new Double3(1, 2, 3), s.Camera.WorldFromCamera.T);
    }

    [Theory]
    [InlineData(0, -1, 0)]
    [InlineData(0, 1, 0)]
    [InlineData(1, 0, 0)]
    [InlineData(0.3, -0.9, 0.2)]
    [InlineData(1e-9, -1, 0)] // next to the antipodal case, where 1 + cos θ cancels
    [InlineData(0, -1, 1e-14)]
    public void PlaneFrameTakesLocalUpToTheNormal(double x, double y, double z)
    {
        var n = new Double3(x, y, z);
        SceneDescription s = Load(Header + $"\"objects\": [ {{ \"type\": \"plane\", \"normal\": [{x:R}, {y:R}, {z:R}] }} ] }}");
        Affine3 m = s.Primitives[0].WorldFromLocal;
        AssertNear(n.Normalized(), m.TransformVector(Double3.UnitY));
        AssertOrthonormalRightHanded(m);
    }

    [Fact]
    public void CommentsTrailingCommasAndByteOrderMarkAreAccepted()
    {
        string json = "\uFEFF// a scene\n{ \"format\": \"xprimeray-scene/1\", /* inline */ \"name\": \"c\",\n \"fields\": [ { \"rOuter\": 2, }, ], }\n";
        SceneDescription s = Load(json);
        Assert.Equal(("c", 2.0), (s.Name, s.Fields[0].ROuter));
    }

    [Fact]
    public void EquirectImageResolvesAgainstTheSceneFolderAndUsesTheLoader()
    {
        string dir = Directory.CreateTempSubdirectory("xprimeray-scene-").FullName;
        try
        {
            Directory.CreateDirectory(Path.Combine(dir, "sky"));
            string image = Path.Combine(dir, "sky", "env.hdr");
            File.WriteAllText(image, "not really an image");
            string scenePath = Path.Combine(dir, "s.json");
            File.WriteAllText(scenePath, Header + "\"background\": { \"type\": \"equirect\", \"file\": \"sky/env.hdr\", \"rotation\": 30, \"intensity\": 2 } }");
            string? asked = null;
            var options = new SceneLoadOptions { LoadImage = p => { asked = p; return (new float[] { 1, 2, 3, 4, 5, 6 }, 2, 1); } };

            BackgroundDesc bg = SceneFileLoader.Load(scenePath, options).Background;

            Assert.Equal(Path.GetFullPath(image), asked);
            Assert.Equal((BackgroundKind.Equirect, 2, 1, 2.0), (bg.Kind, bg.ImageWidth, bg.ImageHeight, bg.Intensity));
            // "rotation": 30 is 30° about +Y, right-handed: the image centre (the sky's −Z) is seen along (−sin 30°, 0, −cos 30°).
            AssertNear(new Double3(-0.5, 0, -Math.Sqrt(3) / 2), bg.WorldFromSky.TransformVector(-Double3.UnitZ));
            Assert.Equal(new float[] { 1, 2, 3, 4, 5, 6 }, bg.ImagePixels);
            Assert.Null(SceneFileLoader.Load(scenePath).Background.ImagePixels); // no loader: existence check only
        }
        finally { Directory.Delete(dir, recursive: true); }
    }

    [Fact]
    public void StarCatalogueAndFootprintSettingMap()
    {
        SceneDescription s = Load(Header + """
            "background": { "type": "stars", "color": [0.01, 0, 0], "stars": [ { "direction": [0, 1, -1], "flux": 2e-4 }, { "direction": [1, 0, 0], "flux": [1, 2, 3] } ] },
            "render": { "footprints": false } }
            """);
        Assert.Equal(BackgroundKind.Stars, s.Background.Kind);
        Assert.Equal(new Double3(0.01, 0, 0), s.Background.Color);
        Assert.Equal([new StarDesc(new Double3(0, 1, -1), new Double3(2e-4, 2e-4, 2e-4)), new StarDesc(Double3.UnitX, new Double3(1, 2, 3))], s.Background.Stars!);
        Assert.False(s.Render.Footprints);
        Assert.Null(Load(Header + "\"name\": \"x\" }").Render.Footprints); // absent: the backend's default
    }

    [Theory]
    [InlineData("solid")]
    [InlineData("gradient")]
    [InlineData("celestial")]
    public void BackgroundRotationUsesTheObjectEulerConventionAlsoForTheFarSky(string type)
    {
        // A field's transform with the same angles is the oracle for the convention (Euler XYZ degrees, X applied first).
        SceneDescription s = Load(Header + $$"""
            "fields": [ { "transform": { "rotation": [90, 30, -45] } } ],
            "background": { "type": "{{type}}", "rotation": [90, 30, -45] },
            "metric": { "type": "Ellis", "farBackground": { "type": "{{type}}", "rotation": [90, 0, 0] } } }
            """);
        AssertNear(s.Fields[0].WorldFromLocal, s.Background.WorldFromSky);
        // Independently: +90° about X takes the sky's +Y (up) to +z and its −Z (front) to +y.
        Affine3 far = s.Metric!.FarBackground!.WorldFromSky;
        AssertNear(Double3.UnitZ, far.TransformVector(Double3.UnitY));
        AssertNear(Double3.UnitY, far.TransformVector(-Double3.UnitZ));
    }

    [Fact]
    public void BackgroundRotationNumberIsDegreesAboutYAndAbsentIsTheIdentity()
    {
        BackgroundDesc Read(string rotation) =>
            Load(Header + $"\"background\": {{ \"type\": \"gradient\"{rotation} }} }}").Background;
        AssertNear(Read(", \"rotation\": [0, 30, 0]").WorldFromSky, Read(", \"rotation\": 30").WorldFromSky);
        // Bit for bit the identity, so the renderer skips the lookup rotation and unrotated scenes render as before.
        Assert.Equal(Affine3.Identity, Read("").WorldFromSky);
    }

    [Fact]
    public void MaterialNamedDefaultReplacesIndexZero()
    {
        SceneDescription s = Load(Header + "\"materials\": { \"default\": { \"baseColor\": [0.1, 0.2, 0.3] } }, \"objects\": [ { \"type\": \"sphere\" } ] }");
        Assert.Equal(new Double3(0.1, 0.2, 0.3), Assert.Single(s.Materials).BaseColor);
        Assert.Equal(0, s.Primitives[0].MaterialIndex);
    }

    private static Affine3 ScaleBy(Affine3 m, double k) => Affine3.FromColumns(m.Column(0) * k, m.Column(1) * k, m.Column(2) * k, m.T);

    private static void AssertOrthonormalRightHanded(Affine3 m, double tol = Tol)
    {
        for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            Assert.Equal(i == j ? 1 : 0, Double3.Dot(m.Column(i), m.Column(j)), tol);
        Assert.Equal(1, m.Determinant(), tol);
    }

    private static void AssertNear(Double3 expected, Double3 actual, double tol = Tol) =>
        Assert.True((expected - actual).Length() <= tol, $"expected {expected}, got {actual}");

    private static void AssertNear(Affine3 expected, Affine3 actual)
    {
        for (int i = 0; i < 3; i++) AssertNear(expected.Column(i), actual.Column(i));
        AssertNear(expected.T, actual.T);
    }
}
