using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>
/// The Gordon tier integrates a smooth optical metric and cannot refract, so a field whose n jumps at its edge is
/// refused there, naming the field and the fix, instead of being crossed on a straight line (issue 16).
/// </summary>
public class GordonIndexJumpTests
{
    private sealed class Nothing : ITransportConsumer
    {
        public bool Ran;
        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct => Ran = true;
    }

    private static SceneSnapshot Gordon(FieldSourceDesc f) => SnapshotBuilder.Build(new SceneDescription
    {
        Fields = [f],
        Render = new RenderSettingsDesc { TransportModel = TransportModel.GordonGeodesic, Integrator = RendererCore.Integrators.IntegratorKind.DOPRI5 },
    });

    [Theory]
    [InlineData(FieldShapeType.SphereRadial)]
    [InlineData(FieldShapeType.BoxVolume)]
    public void AFieldThatJumpsAtItsEdgeIsRefused(FieldShapeType shape)
    {
        // A constant δn = 0.2 inside the support: n jumps from 1.2 to 1 across its boundary.
        var slab = new FieldSourceDesc { Path = "fields/slab", Shape = shape, Curve = FieldCurveType.Linear, A = 1, B = 0, Amplitude = 0.2 };
        var e = Assert.Throws<SnapshotBuildException>(() => TransportSelector.Run(Gordon(slab), new Nothing()));
        Assert.Contains("fields/slab", e.Message);
        Assert.Contains("n jumps by 0.2", e.Message);
        Assert.Contains("transportModel \"Grin\"", e.Message);
    }

    [Fact]
    public void AFieldThatReachesOneAtItsEdgeRuns()
    {
        // The default Linear curve 1 − u is 0 at the edge: continuous, so the Gordon tier integrates it.
        var lens = new FieldSourceDesc { Path = "fields/lens" };
        var run = new Nothing();
        TransportSelector.Run(Gordon(lens), run);
        Assert.True(run.Ran);
    }
}
