using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Film;

/// <summary>
/// Shading a hit allocates nothing per ray or interface event: a field-filled glass ball (the interior tracer, both
/// branches at each surface) over a floor lit by a point light (its shadow ray) and the directional light.
/// </summary>
public class SurfacePathAllocationTests
{
    private static readonly SceneDescription Scene = new()
    {
        Fields = [new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 1 }],
        Primitives =
        [
            new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, MaterialIndex = 1 },
            new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 0, WorldFromLocal = Affine3.Translation(new Double3(0, -1.5, 0)) },
        ],
        Materials = [new MaterialDesc(), new MaterialDesc { Name = "lens", Kind = MaterialKind.Dielectric, InteriorField = "fields/lens" }],
        Light = new LightDesc { Points = [new PointLightDesc { Position = new Double3(1, 2, 2), Intensity = 4 }] },
    };

    private sealed class Measure(SceneSnapshot snapshot) : ITransportConsumer
    {
        public long Allocated = -1;
        public long SecondaryRays;

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            var geometry = new BVHGeometryQueryProvider(snapshot);
            var refine = RefinePolicy.Of(snapshot, transport.CanRetrace);
            var paths = new SurfacePaths<TTransport, TStart, BVHGeometryQueryProvider>(snapshot, transport, geometry, new Background(snapshot.Background), refine, 1 << 16);
            // A hit on the ball's upper front (the refracted ray crosses the lens and lands on the floor or the sky) and one
            // on the floor in front of it (diffuse: the directional and the point light's shadow rays).
            Double3 n = new Double3(0.3, 0.4, 1).Normalized();
            var ball = new GeometryHit { Position = n, Normal = n, InstanceIndex = 0, PrimitiveId = -1 };
            var floor = new GeometryHit { Position = new Double3(0.2, -1.5, 1.2), Normal = Double3.UnitY, InstanceIndex = 1, PrimitiveId = -1 };
            Double3 down = new Double3(-0.1, -0.3, -1).Normalized();
            RowCounters c = default;
            for (int pass = 0; pass < 2; pass++)
            {
                // The first pass warms the JIT and the lazily built structures; the second is measured.
                long before = GC.GetAllocatedBytesForCurrentThread();
                for (int i = 0; i < 50; i++)
                {
                    RefineTally tally = refine.SingleRay;
                    paths.Shade(in ball, down, 1, 1, ref tally, ref c, out _);
                    tally = refine.SingleRay;
                    paths.Shade(in floor, down, 1, 1, ref tally, ref c, out _);
                }
                Allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            }
            SecondaryRays = c.SecondaryRays;
        }
    }

    [Fact]
    public void ShadingThroughAFieldFilledGlassAndUnderAPointLightAllocatesNothing()
    {
        SceneSnapshot snapshot = SnapshotBuilder.Build(Scene);
        var m = new Measure(snapshot);
        TransportSelector.Run(snapshot, m);
        Assert.True(m.SecondaryRays >= 200, $"the ball must split its rays ({m.SecondaryRays} secondary rays)");
        Assert.Equal(0, m.Allocated);
    }
}
