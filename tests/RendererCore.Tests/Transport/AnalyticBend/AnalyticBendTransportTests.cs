using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.AnalyticBend;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Transport.AnalyticBend;

public class AnalyticBendTransportTests
{
    private struct Recorder : ISegmentSink
    {
        public List<RaySeg> Segments;
        public bool Accept(in RaySeg segment) { Segments.Add(segment); return true; }
    }

    [Fact]
    public void ConstantBendTracesACircleOfRadiusOneOverBeta()
    {
        // γ = 1: θ(t) = β·t, curvature β, so the exact path is a circle of radius 1/β through the origin.
        const double beta = 0.2, escape = 6;
        var settings = new TransportSettings(IntegratorKind.RK4, 1e-6, 0.01, 1e-4, 0.05, 0, 1, 4, 100000, escape);
        var transport = new AnalyticBendTransport(beta, 1, 1, attractor: new Double3(0, -1, 0), settings);
        var sink = new Recorder { Segments = new List<RaySeg>() };
        TransportResult r = transport.Advance(new RayState3(default, new Double3(0, 0, -1)), ref sink);
        Assert.Equal(TerminationCode.Escaped, r.Termination);
        Double3 centre = new(0, -1 / beta, 0);
        foreach (RaySeg s in sink.Segments)
        {
            // Midpoint-direction steps of ≤ 0.05 keep points on the circle to O(β²h²) ≈ 1e-4 relative over 6 units.
            Assert.Equal(1 / beta, (s.B - centre).Length(), 3);
            // Exact sagitta of an arc of length L on radius ρ: ρ(1 − cos(L/2ρ)), which the bound must cover.
            double length = s.TraveledB - (sink.Segments.IndexOf(s) == 0 ? 0 : sink.Segments[sink.Segments.IndexOf(s) - 1].TraveledB);
            double sagitta = (1 / beta) * (1 - Math.Cos(length * beta / 2));
            Assert.True(s.RadiusBound >= sagitta, $"bound {s.RadiusBound} < sagitta {sagitta}");
        }
        // Final direction turned by β·t in the plane towards the attractor (−Y).
        double theta = beta * r.Final.PathLength;
        Assert.True((r.Final.Direction - new Double3(0, -Math.Sin(theta), -Math.Cos(theta))).Length() < 1e-9);
    }

    [Fact]
    public void ZeroBetaIsAStraightLineWithZeroEnvelope()
    {
        var settings = new TransportSettings(IntegratorKind.RK4, 1e-6, 0.1, 1e-4, 1, 0, 1, 4, 100000, 10);
        var transport = new AnalyticBendTransport(0, 1, 1, null, settings);
        var sink = new Recorder { Segments = new List<RaySeg>() };
        TransportResult r = transport.Advance(new RayState3(new Double3(1, 2, 3), new Double3(1, 0, 0)), ref sink);
        foreach (RaySeg s in sink.Segments) Assert.True(s.RadiusBound < 1e-8);
        Assert.True(Math.Abs(r.Final.Position.Y - 2) < 1e-12 && Math.Abs(r.Final.Position.Z - 3) < 1e-12);
    }
}
