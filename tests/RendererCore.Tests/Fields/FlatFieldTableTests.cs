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

namespace XPrimeRay.RendererCore.Tests.Fields;

/// <summary>
/// The flattening step GPU kernels read (<see cref="FlatFieldTable"/> records, <see cref="FlatFieldVolumes{TBoxes, TCells}"/>)
/// evaluated on the CPU against the snapshot's <see cref="FieldSystem"/>: n, ∇n, jump crossings and whole GRIN rays must
/// agree bit for bit, with more than four overlapping fields so that the FieldSystem's BVH candidate path (sorted
/// candidates) is compared with the flat table's every-box loop.
/// </summary>
public sealed class FlatFieldTableTests
{
    [Fact]
    public void FlatTableGivesTheFieldSystemsBits()
    {
        SceneSnapshot snapshot = Overlapping();
        FieldSystem reference = snapshot.FieldSystem;
        Assert.True(reference.FieldCount > 4 && snapshot.FieldTLAS is not null, "the BVH candidate path must be the one compared");
        var flat = new TableField<FlatFieldTable>(FlatFieldTable.Of(snapshot.Fields, snapshot.FieldParams));
        var rng = new Random(7);
        int inside = 0;
        for (int k = 0; k < 4000; k++)
        {
            var p = new Double3(rng.NextDouble() * 4 - 2, rng.NextDouble() * 3 - 1.5, rng.NextDouble() * 3 - 1.5);
            double n0 = reference.IndexAt(p, out Double3 g0), n1 = flat.IndexAt(p, out Double3 g1);
            Assert.Equal(BitConverter.DoubleToInt64Bits(n0), BitConverter.DoubleToInt64Bits(n1));
            Assert.Equal(g0, g1);
            if (n0 != 1) inside++;
            var q = new Double3(rng.NextDouble() * 4 - 2, rng.NextDouble() * 3 - 1.5, rng.NextDouble() * 3 - 1.5);
            bool c0 = reference.FirstJumpCrossing(p, q, out int s0, out double t0), c1 = flat.FirstJumpCrossing(p, q, out int s1, out double t1);
            Assert.Equal(c0, c1);
            Assert.Equal(s0, s1);
            Assert.Equal(t0, t1);
            if (c0) Assert.Equal(reference.JumpLevel(s0, p, out _), flat.JumpLevel(s1, p, out _));
        }
        Assert.True(inside > 1000, $"only {inside} points inside a field");
    }

    [Fact]
    public void GrinRaysOverTheFlatFormAreTheCpuRays()
    {
        SceneSnapshot snapshot = Overlapping();
        var settings = TransportSettings.From(snapshot.Render);
        var volumes = FieldVolumes.Of(snapshot);
        var cpu = new GrinRayTransport<FieldSystem, DormandPrince5<GrinState>>(snapshot.FieldSystem, settings, volumes);
        var field = new TableField<FlatFieldTable>(FlatFieldTable.Of(snapshot.Fields, snapshot.FieldParams));
        var flatVolumes = new FlatFieldVolumes<ArrayValues<Aabb3>, ArrayValues<double>>(new ArrayValues<Aabb3>(volumes.Boxes.ToArray()),
            snapshot.CurvatureGrid.Shape, new ArrayValues<double>(snapshot.CurvatureGrid.Cells.ToArray()));
        for (int i = 0; i < 40; i++)
        {
            var start = new RayState3(new Double3(-4, -0.6 + i * 0.03, 0.1), new Double3(1, 0.02 * Math.Sin(i), 0.01 * i - 0.2));
            var a = new Count();
            var b = new Count();
            TransportResult r0 = cpu.Advance(start, ref a);
            var integrator = new DormandPrince5<GrinState>();
            TransportResult r1 = GrinTransport.Advance(in field, ref integrator, start, in settings, in flatVolumes, ref b);
            Assert.Equal(r0.Final.Position, r1.Final.Position);
            Assert.Equal(r0.Final.Direction, r1.Final.Direction);
            Assert.Equal(r0.Steps, r1.Steps);
            Assert.Equal(r0.InterfaceLoss, r1.InterfaceLoss);
            Assert.Equal(a.RadiusSum, b.RadiusSum);
        }
    }

    /// <summary>Six overlapping fields of every shape and several laws along x (more than four: the FieldSystem uses its BVH).</summary>
    private static SceneSnapshot Overlapping()
    {
        var fields = new FieldSourceDesc[6];
        for (int i = 0; i < fields.Length; i++)
            fields[i] = new FieldSourceDesc
            {
                Path = $"f{i}", Shape = i % 2 == 0 ? FieldShapeType.SphereRadial : FieldShapeType.BoxVolume,
                Curve = (FieldCurveType)(i % 4 == 3 ? 5 : i % 4), A = 0.8, B = i % 4 == 1 ? 2.5 : -0.6, C = 0.05, Amplitude = 0.15 + 0.05 * i,
                RInner = 0.1, ROuter = 0.9, WorldFromLocal = Affine3.FromTrs(new Double3(-1.5 + 0.6 * i, 0.1 * i, 0), new Double3(10 * i, 20, 0), new Double3(1, 1, 1)),
            };
        return TransportHarness.Snapshot(fields);
    }

    private struct Count : ISegmentSink
    {
        public double RadiusSum;
        public bool Accept(in RaySeg segment) { RadiusSum += segment.RadiusBound + segment.B.X; return true; }
    }
}
