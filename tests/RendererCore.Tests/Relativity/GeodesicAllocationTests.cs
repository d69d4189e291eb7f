using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>The geodesic hot path (metric, system, integrator, transport) must not touch the GC heap.</summary>
public class GeodesicAllocationTests
{
    private readonly ITestOutputHelper _out;
    public GeodesicAllocationTests(ITestOutputHelper output) { _out = output; }

    private struct CountingSink : ISegmentSink
    {
        public int Count;
        public double Sum;
        public bool Accept(in RaySeg segment) { Count++; Sum += segment.RadiusBound; return true; }
    }

    [Fact]
    public void KerrTransportAllocatesNothingPerRay()
    {
        var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(new KerrSchildMetric(1, 0.9),
            new GeodesicSettings(tolerance: 1e-8, escapeRadius: 200, timeDirection: 1));
        var sink = new CountingSink();
        var ray = new RayState3(new Double3(-100, 6, 1), new Double3(1, 0, 0));
        for (int i = 0; i < 30; i++) t.Advance(ray, ref sink); // JIT warm-up (tiering)
        long before = GC.GetAllocatedBytesForCurrentThread();
        int steps = 0;
        for (int i = 0; i < 20; i++)
            steps += t.Advance(new RayState3(new Double3(-100, 4 + 0.3 * i, 1), new Double3(1, 0, 0)), ref sink).Steps;
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        _out.WriteLine($"{steps} DOPRI5 steps, {allocated} bytes allocated");
        Assert.Equal(0, allocated);
        Assert.True(sink.Count > 0 && double.IsFinite(sink.Sum));
    }
}
