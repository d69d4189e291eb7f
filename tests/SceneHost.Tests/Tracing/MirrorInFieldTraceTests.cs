using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Tracing;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Tracing;

/// <summary>
/// <c>trace</c> through a plane mirror inside a GRIN field symmetric about the mirror's plane: the reflected path is the
/// mirror image of the path that goes on through the plane without the mirror, so its final direction is that path's,
/// reflected. The mirror must reflect the path's tangent at the hit, not the chord it was found on.
/// </summary>
public class MirrorInFieldTraceTests
{
    // n = 1.5 at the origin falling to 1 at r = 3; the plane x = 0 halves it.
    private const string Field = """ "fields": [ { "name": "lens", "curve": "Linear", "amplitude": 0.5, "rOuter": 3 } ], "render": { "integrator": "DOPRI5", "tolerance": 1e-10 }, """;

    [Theory]
    [InlineData(0.4, -0.3)]
    [InlineData(1.1, 0.6)]
    public void TheReflectedPathIsTheMirrorImageOfTheUnfoldedOne(double y, double z)
    {
        string mirrored = "{ \"format\": \"xprimeray-scene/1\"," + Field + """
              "materials": { "mirror": { "type": "mirror", "baseColor": [1, 1, 1] } },
              "objects": [ { "type": "plane", "point": [0, 0, 0], "normal": [1, 0, 0], "material": "mirror" } ] }
            """;
        string unfolded = "{ \"format\": \"xprimeray-scene/1\"," + Field + " \"objects\": [] }";
        var from = new Double3(2.2, y, z);
        var direction = new Double3(-1, 0.15, 0.1).Normalized();
        TraceReport a = TraceScenes.TraceIn(mirrored, from, direction), b = TraceScenes.TraceIn(unfolded, from, direction);
        Assert.Single(a.Interfaces);
        Double3 image = new(-b.Transport.Final.Direction.X, b.Transport.Final.Direction.Y, b.Transport.Final.Direction.Z);
        double error = (a.Transport.Final.Direction.Normalized() - image.Normalized()).Length();
        // Both integrate at 1e-10 per step, but a hit is only placed within τ of the path (docs/GEOMETRY.md: 1e-6 of the
        // scene's diagonal, ≈ 1e-5 here), so the reflected path restarts up to τ off the unfolded one and the lens
        // (focal length a few units) turns that into a few 1e-6 rad: measured 1.6e-6 and below 1e-6. Reflecting the chord
        // instead (off the tangent by ≈ |a|·L/2) was off by 6.0e-4 and 1.3e-3. Bound 1e-5.
        Assert.True(error < 1e-5, $"reflected end direction off the unfolded path's image by {error:E2}");
        // The field really bent the path (the end direction is not the launch direction's image).
        Assert.True((b.Transport.Final.Direction.Normalized() - direction).Length() > 1e-2);
    }
}
