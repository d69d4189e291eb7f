using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>The null projection restores g(k,k) = 0 without touching x, k^i or the time orientation.</summary>
public class NullProjectorTests
{
    [Theory]
    [InlineData(1.0)]
    [InlineData(-1.0)]
    public void ProjectionMakesKNullAndKeepsOrientation(double orientation)
    {
        var m = new KerrSchildMetric(1, 0.9);
        var rng = new Random(17);
        for (int i = 0; i < 50; i++)
        {
            var x = new Vector4d(0, 20 * rng.NextDouble() - 10, 20 * rng.NextDouble() - 10, 20 * rng.NextDouble() - 10);
            m.Metric(in x, out Metric4 g);
            if (m.IsInsideHorizon(in x, 0.1) || g[0, 0] > -0.05) continue; // outside the ergoregion: g_tt < 0
            var k = new Vector4d(orientation * (1 + rng.NextDouble()), rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5);
            var s = new RayState4(in x, in k);
            double before = Math.Abs(g.Norm(in k)) / (k[0] * k[0]);
            new NullProjector().Project(in m, ref s);
            // Quadratic solved in closed form (cancellation-free): |g(k,k)| at rounding, ~1e-15 relative to (k^t)².
            Assert.True(Math.Abs(g.Norm(in s.K)) < 1e-13 * s.K[0] * s.K[0], $"g(k,k) = {g.Norm(in s.K)}");
            Assert.Equal(Math.Sign(orientation), Math.Sign(s.K[0]));
            for (int j = 1; j < 4; j++) Assert.Equal(k[j], s.K[j]);
            for (int j = 0; j < 4; j++) Assert.Equal(x[j], s.X[j]);
            Assert.Equal(before, s.ConstraintDrift, 1e-15 * (1 + before));
        }
    }

    private struct NoSink : ISegmentSink
    {
        public bool Accept(in RaySeg segment) => true;
    }

    [Fact]
    public void ProjectionInTheTransportStopsNullNormAccumulation()
    {
        // A prograde ray grazing the photon region of Kerr a = 0.9 (many steps at strong field). Without projection the
        // running max of |g(k,k)|/(k^t)² is the accumulated drift; with projection every step it is only one
        // step's error. E is not enforced by the projection: its drift must stay within the conservation bound.
        var m = new KerrSchildMetric(1, 0.9);
        var start = new RayState3(new Double3(-60, -4.0, 1.0), new Double3(1, 0, 0));
        GeodesicResult Run(int every)
        {
            var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(m,
                new GeodesicSettings(tolerance: 1e-9, escapeRadius: 80, projectEverySteps: every, timeDirection: 1));
            var sink = new NoSink();
            return t.Advance(t.LaunchFromScene(in start), ref sink);
        }
        GeodesicResult free = Run(0), projected = Run(1);
        var launch = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(m, new GeodesicSettings(timeDirection: 1))
            .LaunchFromScene(in start);
        double e0 = FirstIntegrals.OfKerr(in m, in launch).Energy;
        Assert.Equal(TerminationCode.Escaped, projected.Transport.Termination);
        m.Metric(in projected.Final.X, out Metric4 g);
        Assert.True(Math.Abs(g.Norm(in projected.Final.K)) < 1e-13 * projected.Final.K[0] * projected.Final.K[0]);
        Assert.True(projected.Final.ConstraintDrift < free.Final.ConstraintDrift,
            $"projected {projected.Final.ConstraintDrift:E2} vs free {free.Final.ConstraintDrift:E2}");
        double eDrift = Math.Abs(FirstIntegrals.OfKerr(in m, in projected.Final).Energy - e0) / e0;
        // Tol 1e-9 here (10× looser than the conservation test), so the bound scales to 2e-8.
        Assert.True(eDrift < 2e-8, $"E drift {eDrift:E2}");
    }
}
