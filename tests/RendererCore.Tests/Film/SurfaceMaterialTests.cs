using System;
using System.Linq;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Film;

/// <summary>
/// Mirror and dielectric surfaces in rendered frames, against closed forms: a cube-corner reflector sends every ray
/// back antiparallel (so each pixel sees the sky opposite its own ray, dimmed by three reflectances), and a lossless
/// dielectric in a uniform sky is invisible (R + T = 1 at every interface: the "furnace" test), up to the documented
/// branch pruning.
/// </summary>
public class SurfaceMaterialTests
{
    private readonly ITestOutputHelper _out;
    public SurfaceMaterialTests(ITestOutputHelper output) { _out = output; }

    private static PrimitiveDesc Plane(string name, Double3 normal, int material)
    {
        Double3 helper = Math.Abs(normal.X) < 0.9 ? Double3.UnitX : Double3.UnitY;
        Double3 a = Double3.Cross(helper, normal).Normalized(), b = Double3.Cross(normal, a);
        return new PrimitiveDesc { Path = "objects/" + name, Kind = PrimitiveKind.Plane, MaterialIndex = material,
            WorldFromLocal = Affine3.FromColumns(a, normal, b, default) };
    }

    [Fact]
    public void CornerMirrorReturnsEveryRayAntiparallel()
    {
        // Three mutually perpendicular mirrors through the origin, n_k = (s cos φ_k, s sin φ_k, 1/√3), φ_k = 0°, 120°, 240°:
        // the camera on +z looks into their common corner, and every ray with d·n_k < 0 for all k meets each mirror once.
        double c = 1 / Math.Sqrt(3), s = Math.Sqrt(2.0 / 3);
        var mirror = new MaterialDesc { Name = "mirror", Kind = MaterialKind.Mirror, BaseColor = new Double3(0.9, 0.8, 0.7) };
        var sky = new BackgroundDesc { Kind = BackgroundKind.Gradient, Top = new Double3(0.9, 0.6, 0.2), Bottom = new Double3(0.1, 0.3, 0.8) };
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(new Double3(0.1, -0.2, 5), new Double3(8, 0, 0), Double3.One), FovYDegrees = 12, Width = 24, Height = 16 },
            Primitives = Enumerable.Range(0, 3).Select(k => Plane("m" + k,
                new Double3(s * Math.Cos(k * 2 * Math.PI / 3), s * Math.Sin(k * 2 * Math.PI / 3), c), 1)).ToArray(),
            Materials = [new MaterialDesc(), mirror],
            Background = sky,
        };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);
        var stats = new RenderStats();
        FilmBuffer film = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 2 }, stats);
        var camera = new PinholeCamera(snapshot.Camera);
        var background = new Background(sky);
        Double3 tint = new(0.9 * 0.9 * 0.9, 0.8 * 0.8 * 0.8, 0.7 * 0.7 * 0.7);
        double worst = 0;
        for (int py = 0; py < film.Height; py++)
        for (int px = 0; px < film.Width; px++)
        {
            int i = py * film.Width + px;
            Double3 d = camera.GenerateRay(px, py, 0.5, 0.5).Direction;
            var expected = Double3.Mul(tint, background.Radiance(-d));
            var actual = new Double3(film.Radiance[3 * i], film.Radiance[3 * i + 1], film.Radiance[3 * i + 2]);
            worst = Math.Max(worst, (actual - expected).MaxAbsComponent());
        }
        _out.WriteLine($"corner mirror: worst |pixel − tint³·sky(−d)| {worst:E2}, {stats.SecondaryRays} secondary rays");
        // Three reflections per ray (3 secondary rays per pixel); the film stores floats (rounding ~1e-8 of O(1) values),
        // and the returned direction is −d up to a few ulps, which moves a gradient sky by less than that.
        Assert.Equal(3L * film.Width * film.Height, stats.SecondaryRays);
        Assert.True(worst < 1e-6, $"corner mirror pixel off by {worst:E2}");
    }

    [Theory]
    [InlineData(PrimitiveKind.Sphere)]
    [InlineData(PrimitiveKind.Box)]
    public void LosslessDielectricInAUniformSkyIsInvisible(PrimitiveKind shape)
    {
        var glass = new MaterialDesc { Name = "glass", Kind = MaterialKind.Dielectric, Ior = 1.5 };
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0.2, 0.1, 4)), FovYDegrees = 30, Width = 32, Height = 24 },
            Primitives = [new PrimitiveDesc { Path = "objects/glass", Kind = shape, MaterialIndex = 1,
                WorldFromLocal = Affine3.FromTrs(default, new Double3(20, 35, 0), Double3.One) }],
            Materials = [new MaterialDesc(), glass],
            Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = new Double3(0.5, 0.5, 0.5) },
            // A box traps light by total internal reflection for many bounces: depth 8 (the default) cuts up to 9 % of some
            // pixels' power (measured), so the furnace runs deep enough for the cut to fall below the pruning.
            Render = new RenderSettingsDesc { MaxPathDepth = 32 },
        };
        var stats = new RenderStats();
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 2 }, stats);
        double worst = 0, sum = 0;
        int hits = 0;
        for (int i = 0; i < film.Width * film.Height; i++)
        {
            if (film.InstanceId[i] < 0) continue;
            hits++;
            double dev = Math.Abs(film.Radiance[3 * i] - 0.5) / 0.5;
            worst = Math.Max(worst, dev); sum += dev;
        }
        _out.WriteLine($"{shape}: {hits} glass pixels, worst relative deficit {worst:E2}, mean {sum / hits:E2}; {stats.SecondaryRays} secondary rays, {stats.PathDepthLimited} cut by depth");
        Assert.True(hits > 100, "the glass must fill part of the frame");
        Assert.True(stats.SecondaryRays > 2L * hits, "every glass pixel splits into reflected and refracted rays");
        // Each dropped branch carries < 1e-3 (MinBranchWeight) and depth 8 cuts rays trapped by total internal reflection;
        // a wrong Fresnel pair (R + T ≠ 1) or a lost branch shows as ≥ 4 % (R at normal incidence). Measured worst 2.1e-3
        // (sphere) and 1.5e-3 (box), means 3e-4: a few pruned branches per pixel.
        Assert.True(worst < 0.005, $"{shape}: glass pixel differs from the sky by {worst:P2}");
    }

    [Fact]
    public void LosslessDielectricMeshIsInvisibleToo()
    {
        // Meshes tell inside from outside by the counter-clockwise face normal: the sphere's faces must face outwards.
        // With vertex normals (here the exact sphere normals) refraction follows the smooth surface; a faceted sphere
        // without them traps grazing rays by total internal reflection (a real polyhedron's whispering gallery).
        TriangleMesh facets = ProceduralMeshes.UvSphere(32, 64, 0.8f);
        float[] normals = new float[facets.Positions.Length];
        for (int v = 0; v < facets.VertexCount; v++)
        {
            Double3 n = facets.GetVertex(v).Normalized();
            normals[3 * v] = (float)n.X; normals[3 * v + 1] = (float)n.Y; normals[3 * v + 2] = (float)n.Z;
        }
        var mesh = new TriangleMesh(facets.Positions, facets.Indices, normals);
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            var idx = mesh.Indices;
            Double3 a = mesh.GetVertex(idx[3 * t]), b = mesh.GetVertex(idx[3 * t + 1]), c = mesh.GetVertex(idx[3 * t + 2]);
            var n = Double3.Cross(b - a, c - a);
            if (n.Length() > 1e-12) Assert.True(Double3.Dot(n, a + b + c) > 0, $"triangle {t} faces inwards");
        }
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0.1, 0.1, 4)), FovYDegrees = 30, Width = 32, Height = 24 },
            Meshes = [new MeshDesc { Name = "ball", Mesh = mesh }],
            MeshInstances = [new MeshInstanceDesc { Path = "objects/ball", MeshIndex = 0, MaterialIndex = 1 }],
            Materials = [new MaterialDesc(), new MaterialDesc { Name = "glass", Kind = MaterialKind.Dielectric, Ior = 1.5 }],
            Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = new Double3(0.5, 0.5, 0.5) },
            Render = new RenderSettingsDesc { MaxPathDepth = 32 },
        };
        var stats = new RenderStats();
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 2 }, stats);
        double worst = 0;
        int hits = 0;
        for (int i = 0; i < film.Width * film.Height; i++)
        {
            if (film.InstanceId[i] < 0) continue;
            hits++;
            worst = Math.Max(worst, Math.Abs(film.Radiance[3 * i] - 0.5) / 0.5);
        }
        _out.WriteLine($"mesh ball: {hits} glass pixels, worst relative deficit {worst:E2}, {stats.SecondaryRays} secondary rays, {stats.PathDepthLimited} depth-cut, {stats.MaxSegmentsPerRay} max segments");
        Assert.True(hits > 100 && stats.SecondaryRays > 2L * hits);
        // As for the analytic shapes: pruned branches only (each < 1e-3).
        Assert.True(worst < 0.005, $"mesh glass pixel differs from the sky by {worst:P2}");
    }
}
