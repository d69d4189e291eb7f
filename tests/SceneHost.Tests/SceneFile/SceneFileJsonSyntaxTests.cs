using System.IO;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>Malformed JSON is reported at the reader's position, converted to 1-based line and code-point column.</summary>
public class SceneFileJsonSyntaxTests
{
    [Theory]
    [InlineData("{ \"format\": \"xprimeray-scene/1\"\n  §\"name\": \"x\" }", "$", "comma")]
    [InlineData("{ \"format\": \"xprimeray-scene/1\",\n  \"fields\": [ { \"rOuter\": §NaN } ] }", "$.fields[0]", "NaN or Infinity")]
    [InlineData("{ \"format\": \"xprimeray-scene/1\",\n  \"camera\": { \"fovY\": 60 §\"up\": [0, 1, 0] } }", "$.camera", "comma")]
    [InlineData("{ \"format\": \"xprimeray-scene/1\",\n  \"camera\": { \"position\": [0, 1 §2] } }", "$.camera.position", "comma")]
    [InlineData("{ \"format\": \"xprimeray-scene/1\",\n  §name: \"x\" }", "$", "double quotes")]
    [InlineData("{ \"format\": \"xprimeray-scene/1\",\n  \"name\": §'x' }", "$", "double quotes")]
    [InlineData("{ \"format\": \"xprimeray-scene/1\",\n  \"name\": \"é→x\" §\"y\" }", "$", "comma")] // columns count code points, not UTF-8 bytes
    public void MalformedJsonIsLocatedInItsInnermostContainer(string marked, string container, string fixFragment)
    {
        SceneFileError e = ExpectSingleError(marked, container, "malformed JSON");
        Assert.Contains(fixFragment, e.Fix);
        Assert.DoesNotContain("LineNumber", e.Problem); // the reader's 0-based position suffix is replaced by ours
    }

    [Fact]
    public void UnclosedObjectIsReported()
    {
        SceneFileException e = Fail("{ \"format\": \"xprimeray-scene/1\",\n \"camera\": { \"fovY\": 60 }\n");
        Assert.Contains("malformed JSON", e.Errors[0].Problem);
        Assert.True(e.Line >= 2);
    }

    [Fact]
    public void DuplicateKeyIsAnError()
    {
        ExpectSingleError("{ \"format\": \"xprimeray-scene/1\",\n \"name\": \"a\",\n §\"name\": \"b\" }", "$.name", "duplicate key 'name' (first written at line 2)");
    }

    [Fact]
    public void EmptyFileAndNonObjectRootAreErrors()
    {
        Assert.Contains("malformed JSON", Fail("  // nothing\n").Errors[0].Problem);
        ExpectSingleError("§[1, 2]", "$", "a scene must be a JSON object");
    }

    [Fact]
    public void ByteOrderMarkDoesNotShiftColumns()
    {
        SceneFileError e = ExpectSingleError("\uFEFF{ \"format\": \"xprimeray-scene/1\", §\"nam\": 1 }".Replace("\uFEFF", "") , "$.nam", "unknown key 'nam'");
        SceneFileException withBom = Fail("\uFEFF{ \"format\": \"xprimeray-scene/1\", \"nam\": 1 }");
        Assert.Equal((e.Line, e.Column), (withBom.Line, withBom.Column));
    }

    [Fact]
    public void UnreadableFileNamesTheFullPath()
    {
        string missing = Path.Combine(Path.GetTempPath(), "xprimeray-missing-scene.json");
        SceneFileException e = Assert.Throws<SceneFileException>(() => SceneFileLoader.Load(missing));
        Assert.Equal((missing, 1, 1), (e.File, e.Line, e.Column));
        Assert.Contains(Path.GetFullPath(missing), e.Errors[0].Fix);
    }
}
