using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>Any GRIN scene as Tier-2 null geodesics of its Gordon metric (transportModel GordonGeodesic).</summary>
public class UpwardBridgeTests
{
    // A smooth Gaussian lens (n − 1 = 0.3 e^{−r²}, cut at r = 5 where it is 4e-12) and a shifted weaker one.
    private static readonly FieldSourceDesc[] Lenses =
    [
        new() { Path = "fields/a", Curve = FieldCurveType.Expression, Expression = "1 + 0.3*exp(-r^2)", ROuter = 5 },
        new() { Path = "fields/b", Curve = FieldCurveType.Expression, Expression = "1 + 0.1*exp(-r^2/2)", ROuter = 7,
                WorldFromLocal = Affine3.Translation(new Double3(0.5, -0.4, 1)) },
    ];

    private static SceneSnapshot Scene(TransportModel model) => SnapshotBuilder.Build(new SceneDescription
    {
        Fields = Lenses,
        Render = new RenderSettingsDesc
        {
            TransportModel = model, Integrator = IntegratorKind.DOPRI5, Tolerance = 1e-11, StepLength = 0.01,
            MinStepLength = 1e-9, MaxStepLength = 0.2, CollisionEveryNSteps = 1, MaxSteps = 100_000, EscapeRadius = 30,
        },
    });

    private sealed class One(RayState3 start) : ITransportConsumer
    {
        public TransportResult Result;
        public SegmentRecorder Sink = new();
        public string Transport = "";

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            Transport = typeof(TTransport).Name;
            Result = transport.Advance(start, ref Sink);
        }
    }

    [Theory]
    [InlineData(0.4, 0.0)]
    [InlineData(0.9, -0.3)]
    [InlineData(-1.2, 0.6)]
    public void MediumAtRestReproducesTheTierZeroGrinRay(double y0, double z0)
    {
        var start = new RayState3(new Double3(-10, y0, z0), Double3.UnitX, 0);
        var grin = new One(start);
        TransportSelector.Run(Scene(TransportModel.Grin), grin);
        var gordon = new One(start);
        TransportSelector.Run(Scene(TransportModel.GordonGeodesic), gordon);

        Assert.StartsWith("GrinRayTransport", grin.Transport);
        Assert.StartsWith("GeodesicTransport", gordon.Transport);
        Assert.Equal(TerminationCode.Escaped, grin.Result.Termination);
        Assert.Equal(TerminationCode.Escaped, gordon.Result.Termination);
        // Both leave the lenses on straight lines; the affine parameters differ, so compare the exit lines
        // themselves: unit direction d and moment p × d (the same for every point of a line). The deflection is
        // O(0.1), so agreement to 1e-7 means the paths coincide; both integrators run at 1e-11 per step over
        // ~10³ steps, and the geodesic's exit direction comes from a 1e-6 central difference (error ~1e-12·|k'|).
        RayState3 a = grin.Result.Final, b = gordon.Result.Final;
        Assert.True((a.Direction - start.Direction).Length() > 1e-2, "the test ray must actually bend");
        Assert.True((a.Direction - b.Direction).Length() < 1e-7, $"directions {a.Direction} vs {b.Direction}");
        Double3 ma = Double3.Cross(a.Position, a.Direction), mb = Double3.Cross(b.Position, b.Direction);
        Assert.True((ma - mb).Length() < 1e-6, $"moments {ma} vs {mb}");
        // Both emit RaySeg chains: contiguous, starting at the origin, path length increasing.
        Assert.Equal(start.Position, gordon.Sink.Segments[0].A);
        for (int i = 1; i < gordon.Sink.Segments.Count; i++)
        {
            Assert.Equal(gordon.Sink.Segments[i - 1].B, gordon.Sink.Segments[i].A);
            Assert.True(gordon.Sink.Segments[i].TraveledB > gordon.Sink.Segments[i - 1].TraveledB);
        }
    }

    [Fact]
    public void EffectiveConfigShowsTheTransportModel()
    {
        var scene = new SceneDescription { Render = new RenderSettingsDesc { TransportModel = TransportModel.GordonGeodesic } };
        EffectiveConfig c = ConfigResolver.Resolve(scene, "0", new ResearchModeConfig());
        Assert.Equal("GordonGeodesic", c.Values["raymarch.transportModel"]);
        // The bridge integrates with DOPRI5 whatever the Tier-0 integrator says; the config says what runs.
        Assert.Equal("DOPRI5", c.Values["raymarch.integrator"]);
        EffectiveConfig grin = ConfigResolver.Resolve(new SceneDescription(), "0", new ResearchModeConfig());
        Assert.Equal("Grin", grin.Values["raymarch.transportModel"]);
        Assert.NotEqual(grin.Hash, c.Hash);
    }

    [Fact]
    public void RefusesSuperluminalMediaAndSubluminalIndexWithoutOptIn()
    {
        var slow = new FieldSourceDesc { Path = "fields/glass", Curve = FieldCurveType.Expression, Expression = "1.5", ROuter = 2 };
        var index = new BumpIndex(0, default, 1); // n = 1 everywhere: only the speed matters for the first cases
        // Rigid rotation Ω = 0.4 over a box of half-size 2: corner speed 0.4·2√2 = 1.13 ≥ 1 — refused, field named.
        var spinning = slow with { Velocity = new MediumVelocityDesc { Kind = MediumVelocityKind.RigidRotation, AngularVelocity = new Double3(0, 0, 0.4) } };
        var e = Assert.Throws<SnapshotBuildException>(() => GordonMedium.From([spinning], index));
        Assert.Contains("fields/glass", e.Message);
        Assert.Contains("|v|", e.Message);
        // Ω = 0.3: corner speed 0.85 < 1 — accepted.
        GordonMedium.From([slow with { Velocity = new MediumVelocityDesc { Kind = MediumVelocityKind.RigidRotation, AngularVelocity = new Double3(0, 0, 0.3) } }], index);
        // Expression speeds are sampled: v_x = 0.6·x reaches 1.2 at the support's edge.
        var expr = slow with { Velocity = new MediumVelocityDesc { Kind = MediumVelocityKind.Expression, Components = ["0.6*x", "0", "0"] } };
        Assert.Throws<SnapshotBuildException>(() => GordonMedium.From([expr], index));

        // n = 0.8 inside: refused unless the field opts in.
        var thin = new FieldSourceDesc { Path = "fields/plasma", Curve = FieldCurveType.Expression, Expression = "0.8", ROuter = 1 };
        SceneSnapshot snap = TransportHarness.Snapshot(thin);
        var refusal = Assert.Throws<SnapshotBuildException>(() => GordonMedium.From([thin], snap.FieldSystem));
        Assert.Contains("allowSubluminalIndex", refusal.Message);
        GordonMedium.From([thin with { AllowSubluminalIndex = true }], snap.FieldSystem);
        Assert.Throws<SnapshotBuildException>(() => GordonMedium.AtRest(snap));
    }
}
