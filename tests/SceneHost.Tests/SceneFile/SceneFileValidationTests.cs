using System.IO;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>Each rule of the format: one bad value, one error, at the marked token, with the right JSON path.</summary>
public class SceneFileValidationTests
{
    [Theory]
    // unknown keys, with the closest known key
    [InlineData("\"fields\": [ { §\"rOutr\": 2 } ] }", "$.fields[0].rOutr", "unknown key 'rOutr' in field 0", "did you mean 'rOuter'?")]
    [InlineData("\"fields\": [ {}, { §\"Router\": 2 } ] }", "$.fields[1].Router", "unknown key 'Router'", "keys are case-sensitive: did you mean 'rOuter'?")]
    [InlineData("§\"camra\": {} }", "$.camra", "unknown key 'camra' in the scene", "did you mean 'camera'?")]
    [InlineData("\"objects\": [ { \"type\": \"plane\", §\"radius\": 1 } ] }", "$.objects[0].radius", "unknown key 'radius' in a 'plane' object", "known keys here: type, name, point, normal, material")]
    // material kinds: a key the kind does not read is an error, not ignored
    [InlineData("\"materials\": { \"m\": { §\"ior\": 1.3 } } }", "$.materials.m.ior", "\"ior\" does not apply to a diffuse material", "a diffuse material reads \"baseColor\", \"emission\", \"checker\"")]
    [InlineData("\"materials\": { \"m\": { \"type\": \"mirror\", §\"emission\": [1, 1, 1] } } }", "$.materials.m.emission", "does not apply to a mirror material", "")]
    [InlineData("\"materials\": { \"m\": { \"type\": §\"glass\" } } }", "$.materials.m.type", "unknown material type 'glass'", "allowed values: diffuse, mirror, dielectric, emissive")]
    [InlineData("\"materials\": { \"m\": { \"type\": \"dielectric\", \"ior\": §0 } } }", "$.materials.m.ior", "ior must be greater than 0", "")]
    [InlineData("\"render\": { \"maxPathDepth\": §0 } }", "$.render.maxPathDepth", "maxPathDepth must be", "")]
    [InlineData("\"render\": { \"maxPathDepth\": §65 } }", "$.render.maxPathDepth", "maxPathDepth must be", "")]
    // wrong types
    [InlineData("\"camera\": { \"fovY\": §\"60\" } }", "$.camera.fovY", "expected a number but found the string \"60\"", "remove the quotes")]
    [InlineData("\"name\": §3 }", "$.name", "expected a string but found the number 3", "double quotes")]
    [InlineData("\"render\": { \"fieldGrid\": { \"enabled\": §\"true\" } } }", "$.render.fieldGrid.enabled", "expected true or false", "without quotes")]
    [InlineData("\"camera\": §[] }", "$.camera", "expected an object for the camera", "")]
    [InlineData("\"camera\": { \"position\": §null } }", "$.camera.position", "but found null", "remove the key")]
    [InlineData("\"fields\": §{} }", "$.fields", "expected an array", "")]
    [InlineData("\"render\": { \"maxSteps\": §2.5 } }", "$.render.maxSteps", "must be a whole number", "")]
    // wrong array lengths
    [InlineData("\"camera\": { \"position\": §[0, 1] } }", "$.camera.position", "needs exactly 3 numbers but has 2", "[x, y, z]")]
    [InlineData("\"camera\": { \"resolution\": §[640] } }", "$.camera.resolution", "exactly 2 numbers [width, height] but has 1", "")]
    // non-finite numbers
    [InlineData("\"light\": { \"intensity\": §1e400 } }", "$.light.intensity", "the number 1e400 is not finite", "finite")]
    [InlineData("\"camera\": { \"position\": [0, §-1e999, 0] } }", "$.camera.position[1]", "not finite", "")]
    // radii
    [InlineData("\"objects\": [ { \"type\": \"sphere\", \"radius\": §-1 } ] }", "$.objects[0].radius", "radius must be greater than 0 but is -1", "positive")]
    [InlineData("\"objects\": [ { \"type\": \"disk\", \"radius\": §0 } ] }", "$.objects[0].radius", "radius must be greater than 0 but is 0", "")]
    [InlineData("\"fields\": [ { \"rInner\": §-0.5 } ] }", "$.fields[0].rInner", "rInner must not be negative", "")]
    [InlineData("\"fields\": [ { \"rOuter\": §0 } ] }", "$.fields[0].rOuter", "rOuter must be greater than 0", "")]
    [InlineData("\"fields\": [ { \"rInner\": §2, \"rOuter\": 1 } ] }", "$.fields[0].rInner", "rInner (2) must be smaller than rOuter (1)", "")]
    [InlineData("\"fields\": [ { \"rInner\": §1, \"rOuter\": 1 } ] }", "$.fields[0].rInner", "rInner (1) must be smaller than rOuter (1)", "")]
    [InlineData("\"objects\": [ { \"type\": \"disk\", \"radius\": 1, \"innerRadius\": §1 } ] }", "$.objects[0].innerRadius", "innerRadius (1) must be smaller than radius (1)", "")]
    // camera
    [InlineData("\"camera\": { \"resolution\": [§0, 360] } }", "$.camera.resolution[0]", "resolution width must be between 1 and 16384 but is 0", "")]
    [InlineData("\"camera\": { \"resolution\": [640, §16385] } }", "$.camera.resolution[1]", "resolution height must be between 1 and 16384 but is 16385", "")]
    [InlineData("\"camera\": { \"samplesPerPixel\": §0 } }", "$.camera.samplesPerPixel", "samplesPerPixel must be at least 1 but is 0", "")]
    [InlineData("\"camera\": { \"fovY\": §0 } }", "$.camera.fovY", "fovY must lie strictly between 0 and 180 degrees but is 0", "")]
    [InlineData("\"camera\": { \"fovY\": §180 } }", "$.camera.fovY", "strictly between 0 and 180", "")]
    [InlineData("\"camera\": { \"position\": [1, 2, 3], \"lookAt\": §[1, 2, 3] } }", "$.camera.lookAt", "lookAt equals the camera position", "")]
    [InlineData("\"camera\": { \"position\": [0, 5, 0], \"lookAt\": [0, 0, 0], \"up\": §[0, 2, 0] } }", "$.camera.up", "parallel to 'up'", "")]
    [InlineData("\"camera\": { \"position\": [0, 5, 0], \"lookAt\": §[0, 0, 0] } }", "$.camera.lookAt", "parallel to 'up'", "")]
    [InlineData("\"camera\": { \"lookAt\": [0, 0, -1], \"rotation\": §[0, 0, 0] } }", "$.camera.rotation", "both 'lookAt' and 'rotation'", "")]
    [InlineData("\"camera\": { \"position\": §[0, 0], \"lookAt\": [0, 0, 0] } }", "$.camera.position", "needs exactly 3 numbers", "")]
    [InlineData("\"camera\": { \"up\": §[0, 1, 0] } }", "$.camera.up", "'up' is used only together with 'lookAt'", "")]
    // zero vectors and scales
    [InlineData("\"objects\": [ { \"type\": \"plane\", \"normal\": §[0, 0, 0] } ] }", "$.objects[0].normal", "normal is the zero vector", "")]
    [InlineData("\"light\": { \"direction\": §[0, 0, 0] } }", "$.light.direction", "direction is the zero vector", "")]
    [InlineData("\"fields\": [ { \"transform\": { \"scale\": §0 } } ] }", "$.fields[0].transform.scale", "scale must not be 0", "")]
    [InlineData("\"fields\": [ { \"transform\": { \"scale\": [1, §0, 1] } } ] }", "$.fields[0].transform.scale[1]", "scale[1] must not be 0", "")]
    [InlineData("\"objects\": [ { \"type\": \"box\", \"size\": [1, 1, §0] } ] }", "$.objects[0].size[2]", "size[2] must be greater than 0", "")]
    // render settings
    [InlineData("\"render\": { \"tolerance\": §0 } }", "$.render.tolerance", "tolerance must be greater than 0", "")]
    [InlineData("\"render\": { \"stepPolicy\": { \"minStepLength\": §0.5, \"maxStepLength\": 0.1 } } }", "$.render.stepPolicy.minStepLength", "minStepLength (0.5) is larger than maxStepLength (0.1)", "")]
    [InlineData("\"render\": { \"maxSteps\": §0 } }", "$.render.maxSteps", "maxSteps must be at least 1 but is 0", "")]
    [InlineData("\"render\": { \"collisionEveryNSteps\": §0 } }", "$.render.collisionEveryNSteps", "collisionEveryNSteps must be at least 1 but is 0", "")]
    [InlineData("\"render\": { \"maxSteps\": §3e9 } }", "$.render.maxSteps", "maxSteps must be at most 2147483647 but is 3e9", "")]
    // a bad value is reported once, not again by the cross-key rule it feeds
    [InlineData("\"fields\": [ { \"rInner\": 2, \"rOuter\": §-1 } ] }", "$.fields[0].rOuter", "rOuter must be greater than 0", "")]
    [InlineData("\"objects\": [ { \"type\": \"disk\", \"radius\": §-3, \"innerRadius\": 1 } ] }", "$.objects[0].radius", "radius must be greater than 0", "")]
    [InlineData("\"render\": { \"stepPolicy\": { \"minStepLength\": 1, \"maxStepLength\": §0 } } }", "$.render.stepPolicy.maxStepLength", "maxStepLength must be greater than 0", "")]
    [InlineData("\"render\": { \"seed\": §-1 } }", "$.render.seed", "seed must be a whole number from 0", "")]
    // enums
    [InlineData("\"render\": { \"integrator\": §\"RK5\" } }", "$.render.integrator", "unknown integrator 'RK5'", "did you mean 'RK4'? allowed values: Euler, Midpoint, RK4, RKF45, DOPRI5, Verlet")]
    [InlineData("\"fields\": [ { \"shape\": §\"Cube\" } ] }", "$.fields[0].shape", "unknown field shape 'Cube'", "allowed values: SphereRadial, BoxVolume")]
    [InlineData("\"fields\": [ { \"flags\": [\"Disabled\", §\"Hidden\"] } ] }", "$.fields[0].flags[1]", "unknown field flag 'Hidden'", "allowed values: Disabled, SlabY")]
    [InlineData("\"objects\": [ { \"type\": §\"cone\" } ] }", "$.objects[0].type", "unknown object type 'cone'", "allowed values: sphere, box, plane, disk")]
    [InlineData("\"background\": { \"type\": §\"sky\" } }", "$.background.type", "unknown background type 'sky'", "solid, gradient, celestial, equirect, stars")]
    [InlineData("\"background\": §{ \"type\": \"stars\" } }", "$.background", "a 'stars' background needs its catalogue 'stars'", "\"flux\"")]
    [InlineData("\"background\": { \"type\": \"stars\", \"stars\": [ §{ \"direction\": [0, 0, -1] } ] } }", "$.background.stars[0]", "a star has no 'flux'", "[r, g, b]")]
    [InlineData("\"background\": { \"type\": \"stars\", \"stars\": [ { \"direction\": §[0, 0, 0], \"flux\": 1 } ] } }", "$.background.stars[0].direction", "direction is the zero vector", "")]
    [InlineData("\"background\": { \"type\": \"stars\", \"stars\": [ { \"direction\": [0, 0, -1], \"flux\": §-1 } ] } }", "$.background.stars[0].flux", "flux must not be negative", "")]
    [InlineData("\"render\": { \"footprints\": §\"yes\" } }", "$.render.footprints", "expected", "")]
    [InlineData("\"objects\": [ §{ \"radius\": 1 } ] }", "$.objects[0]", "the object has no 'type'", "sphere, box, plane, disk")]
    // curves, profiles and expressions
    [InlineData("\"fields\": [ { \"curve\": \"Linear\", \"profile\": §\"Eaton\" } ] }", "$.fields[0].profile", "both 'curve' and 'profile'", "")]
    [InlineData("\"fields\": [ { \"curve\": §\"Luneburg\" } ] }", "$.fields[0].curve", "'Luneburg' is a lens profile", "\"profile\": \"Luneburg\"")]
    [InlineData("\"fields\": [ §{ \"curve\": \"Expression\" } ] }", "$.fields[0]", "curve 'Expression' needs a formula 'n'", "")]
    [InlineData("\"fields\": [ { \"curve\": \"Linear\", \"n\": §\"1\" } ] }", "$.fields[0].n", "'n' is used only when", "")]
    [InlineData("\"fields\": [ { \"shape\": \"SphereRadial\", \"flags\": §[\"SlabY\"] } ] }", "$.fields[0].flags", "'SlabY' applies only to shape 'BoxVolume'", "")]
    // materials and names
    [InlineData("\"materials\": { \"checker\": {} }, \"objects\": [ { \"type\": \"sphere\", \"material\": §\"chekcer\" } ] }", "$.objects[0].material", "unknown material 'chekcer'", "did you mean 'checker'? known materials: default, checker")]
    [InlineData("\"materials\": { \"m\": { \"baseColor\": [0.5, §-0.1, 0] } } }", "$.materials.m.baseColor[1]", "baseColor[1] must not be negative", "")]
    [InlineData("\"materials\": { \"m\": { \"checker\": { \"scale\": §0 } } } }", "$.materials.m.checker.scale", "scale must be greater than 0", "")]
    [InlineData("\"fields\": [ { \"name\": \"a\" }, { \"name\": §\"a\" } ] }", "$.fields[1].name", "duplicate path 'fields/a'", "different name")]
    [InlineData("\"objects\": [ { \"type\": \"sphere\" }, { \"type\": \"sphere\", \"name\": §\"0\" } ] }", "$.objects[1].name", "duplicate path 'objects/0'", "")]
    // format tag
    [InlineData("\"format\": §\"xprimeray-scene/2\" }", "$.format", "unsupported scene format 'xprimeray-scene/2'", "reads only \"xprimeray-scene/1\"")]
    [InlineData("\"background\": §{ \"type\": \"equirect\" } }", "$.background", "an equirect background needs an image 'file'", "")]
    // background rotation (the scene's and a wormhole's far sky)
    [InlineData("\"background\": { \"type\": \"celestial\", \"rotation\": §[90, 0] } }", "$.background.rotation", "rotation needs exactly 3 numbers but has 2", "[x, y, z]")]
    [InlineData("\"background\": { \"type\": \"gradient\", \"rotation\": [0, §1e999, 0] } }", "$.background.rotation[1]", "not finite", "finite")]
    [InlineData("\"background\": { \"type\": \"solid\", \"rotation\": §-1e400 } }", "$.background.rotation", "not finite", "finite")]
    [InlineData("\"background\": { \"type\": \"celestial\", \"rotation\": §\"90\" } }", "$.background.rotation", "expected Euler XYZ degrees [x, y, z] or a number", "[90, 0, 0]")]
    [InlineData("\"metric\": { \"type\": \"Ellis\", \"farBackground\": { \"type\": \"celestial\", \"rotation\": §[0, 0, 0, 90] } } }", "$.metric.farBackground.rotation", "rotation needs exactly 3 numbers but has 4", "")]
    public void EachRuleReportsOneLocatedError(string body, string jsonPath, string problem, string fix)
    {
        string marked = body.StartsWith("\"format\"") ? "{\n" + body : Header + body;
        SceneFileError error = ExpectSingleError(marked, jsonPath, problem);
        Assert.Contains(fix, error.Fix);
    }

    [Fact]
    public void MissingFormatPointsAtTheRootObject()
    {
        SceneFileError e = ExpectSingleError("// no tag\n  §{ \"name\": \"x\" }", "$", "missing required key 'format'");
        Assert.Contains("\"format\": \"xprimeray-scene/1\"", e.Fix);
    }

    [Fact]
    public void OtherFormatVersionStopsBeforeCheckingKeysItDoesNotKnow()
    {
        SceneFileException e = Fail("{ \"format\": \"xprimeray-scene/2\", \"warp\": 1, \"camera\": { \"fovY\": -3 } }");
        Assert.Single(e.Errors);
    }

    [Fact]
    public void FailingExpressionReportsTheCompilerMessage()
    {
        var options = new SceneLoadOptions { ValidateExpression = f => f.Contains('$') ? "unexpected '$' at column 5" : null };
        SceneFileError e = ExpectSingleError(Header + "\"fields\": [ { \"curve\": \"expression\", \"n\": §\"1 + $\" } ] }",
            "$.fields[0].n", "does not compile: unexpected '$' at column 5", options);
        Assert.Null(Record.Exception(() => Load(Header + "\"fields\": [ { \"curve\": \"Expression\", \"n\": \"1 + r\" } ] }", options)));
    }

    [Fact]
    public void MissingImageNamesTheResolvedPath()
    {
        string dir = Path.Combine(Path.GetTempPath(), "xprimeray-no-such-dir");
        SceneFileError e = ExpectSingleError(Header + "\"background\": { \"type\": \"equirect\", \"file\": §\"sky/none.hdr\" } }",
            "$.background.file", Path.GetFullPath(Path.Combine(dir, "sky", "none.hdr")), baseDirectory: dir);
        Assert.Contains("relative paths are resolved against the scene file's folder", e.Fix);
    }

    [Fact]
    public void FailingImageLoaderIsReportedAtTheFileKey()
    {
        string file = Path.GetTempFileName();
        try
        {
            var options = new SceneLoadOptions { LoadImage = _ => throw new InvalidDataException("bad header") };
            ExpectSingleError(Header + $"\"background\": {{ \"type\": \"equirect\", \"file\": §\"{Path.GetFileName(file)}\" }} }}",
                "$.background.file", "bad header", options, Path.GetDirectoryName(file));
        }
        finally { File.Delete(file); }
    }

    [Fact]
    public void AllErrorsOfAFileAreReportedInFileOrder()
    {
        // Materials are checked before objects, so the materials error (line 4) is found before the object error (line 3);
        // the list still follows the file.
        string json = Header +
            "\"camera\": { \"fovY\": 200 },\n" +
            "\"objects\": [ { \"type\": \"sphere\", \"radius\": 0 } ],\n" +
            "\"materials\": { \"m\": { \"baseColor\": 1 } } }";
        SceneFileException e = Fail(json);
        Assert.Equal(["$.camera.fovY", "$.objects[0].radius", "$.materials.m.baseColor"], [e.Errors[0].JsonPath, e.Errors[1].JsonPath, e.Errors[2].JsonPath]);
        Assert.Equal(3, e.Errors.Count);
        Assert.Equal([2, 3, 4], [e.Errors[0].Line, e.Errors[1].Line, e.Errors[2].Line]);
        Assert.Equal((VirtualPath, 2, e.Errors[0].Column, "$.camera.fovY"), (e.File, e.Line, e.Column, e.JsonPath));
        Assert.Equal(string.Join(System.Environment.NewLine, e.Errors), e.Message);
    }
}
