using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Transport;

/// <summary>The hot loop must not allocate: measured with the thread's allocation counter, which is exact.</summary>
public class TransportAllocationTests
{
    private static long TraceMany<TIntegrator>(in FieldSystem field, in TransportSettings settings, in FieldVolumes volumes, int rays)
        where TIntegrator : struct, IIntegrator<GrinState>
    {
        var sink = new CountingSink();
        long steps = 0;
        for (int i = 0; i < rays; i++)
        {
            // A 32×32-ish beam of parallel rays across the lens (and some that miss it).
            double x = -1.1 + 2.2 * (i % 32) / 31.0, y = -1.1 + 2.2 * (i / 32 % 32) / 31.0;
            var integrator = default(TIntegrator);
            TransportResult r = GrinTransport.Advance(in field, ref integrator, new RayState3(new Double3(x, y, -3), Double3.UnitZ),
                in settings, in volumes, ref sink);
            steps += r.Steps;
        }
        return steps + sink.Count;
    }

    [Theory]
    [InlineData(IntegratorKind.RK4)]
    [InlineData(IntegratorKind.DOPRI5)]
    public void TracingThroughALuneburgLensAllocatesNothing(IntegratorKind kind)
    {
        SceneSnapshot lens = TransportHarness.Snapshot(new FieldSourceDesc { Path = "lens", Curve = FieldCurveType.Luneburg, ROuter = 1 });
        FieldSystem field = lens.FieldSystem;
        var volumes = FieldVolumes.Of(lens);
        var settings = TransportSettings.From(new RenderSettingsDesc()).With(kind, 1e-6, 0.05);
        for (int warm = 0; warm < 3; warm++) TraceMany(kind, in field, in settings, in volumes); // JIT and tiering happen here
        long before = GC.GetAllocatedBytesForCurrentThread();
        long work = TraceMany(kind, in field, in settings, in volumes);
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.True(work > 1000, "the rays must have done work");
        // Exact: the counter is per thread and nothing else runs on this thread inside the window.
        Assert.Equal(0, allocated);
    }

    [Fact]
    public void RefractingAtIndexJumpsAllocatesNothing()
    {
        // A homogeneous n = 1.5 ball with a jump at its rim: every ray that meets it locates two interfaces.
        SceneSnapshot ball = TransportHarness.Snapshot(new FieldSourceDesc { Path = "ball", Curve = FieldCurveType.Linear, A = 1, B = 0, Amplitude = 0.5, ROuter = 1 });
        FieldSystem field = ball.FieldSystem;
        var volumes = FieldVolumes.Of(ball);
        var settings = TransportSettings.From(new RenderSettingsDesc()).With(IntegratorKind.RK4, 1e-6, 0.05);
        for (int warm = 0; warm < 3; warm++) TraceMany(IntegratorKind.RK4, in field, in settings, in volumes);
        long before = GC.GetAllocatedBytesForCurrentThread();
        long work = TraceMany(IntegratorKind.RK4, in field, in settings, in volumes);
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.True(work > 1000, "the rays must have done work");
        Assert.Equal(0, allocated);
    }

    private static long TraceMany(IntegratorKind kind, in FieldSystem field, in TransportSettings settings, in FieldVolumes volumes) =>
        kind == IntegratorKind.RK4
            ? TraceMany<RungeKutta4<GrinState>>(in field, in settings, in volumes, 1000)
            : TraceMany<DormandPrince5<GrinState>>(in field, in settings, in volumes, 1000);
}
