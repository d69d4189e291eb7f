using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Transport;

/// <summary>The three transport models of charter §13.1 say what they are (the effective config reports the choice by name).</summary>
public class TransportModelKindTests
{
    [Fact]
    public void EachSystemReportsItsModel()
    {
        Assert.Equal(TransportModelKind.Grin, new GrinRaySystem<FieldSystem>(default).ModelKind);
        Assert.Equal(TransportModelKind.Geodesic, new GeodesicSystem<KerrSchildMetric>(new KerrSchildMetric(1, 0.5)).ModelKind);
        Assert.Equal(TransportModelKind.GordonAdapter, default(GeodesicSystem<GordonMetric<FieldSystem>>).ModelKind);
    }
}
