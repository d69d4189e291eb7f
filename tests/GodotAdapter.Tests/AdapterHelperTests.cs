using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using System.Threading;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Godot;
using Xunit;
using CoreBuilder = XPrimeRay.RendererCore.Snapshot.SnapshotBuilder;

namespace XPrimeRay.GodotAdapter.Tests;

public class AdapterHelperTests
{
    /// <summary>Records the thread of every geometry query, answering with the internal analytic geometry.</summary>
    private readonly struct ThreadRecordingQuery(BVHGeometryQueryProvider inner, HashSet<int> threads) : IGeometryQueryProvider
    {
        public bool ClosestHit(in RaySeg segment, out GeometryHit hit, out int candidates)
        {
            lock (threads) threads.Add(Environment.CurrentManagedThreadId);
            return inner.ClosestHit(segment, out hit, out candidates);
        }

        public bool CapsuleTouchesSurface(in RaySeg segment)
        {
            lock (threads) threads.Add(Environment.CurrentManagedThreadId);
            return inner.CapsuleTouchesSurface(segment);
        }
    }

    private static SceneSnapshot SmallScene() => CoreBuilder.Build(new SceneDescription
    {
        Camera = new CameraDesc { Width = 24, Height = 16, WorldFromCamera = Affine3.Translation(new Double3(0, 0, 4)) },
        Fields = [new FieldSourceDesc { Path = "fields/lens", Amplitude = 0.2, ROuter = 1.2, WorldFromLocal = Affine3.Translation(new Double3(0, 0, 1.5)) }],
        Primitives = [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere }],
    });

    [Fact]
    public void SerialPass2BandsKeepsEveryGeometryQueryOnTheCallingThreadAndChangesNoPixel()
    {
        // Oracle for the image: the same orchestrated frame with parallel Pass-2 (results are thread-independent).
        SceneSnapshot snapshot = SmallScene();
        var threads = new HashSet<int>();
        var film = new FilmBuffer(24, 16);
        var serial = new SerialPass2Bands(BandRenderers.Create(snapshot, new ThreadRecordingQuery(new BVHGeometryQueryProvider(snapshot), threads), film, 4096,
            deferPass2: true));
        var legacy = new FrameOrchestrator(snapshot, new FrameBudgets { UpdateEveryFrameMaxRowsPerStep = 4 }, threads: 4, serial);
        int caller = Environment.CurrentManagedThreadId;
        while (!legacy.IsComplete) legacy.RenderStep();
        Assert.Equal(new[] { caller }, threads.ToArray());

        var parallel = new FrameOrchestrator(snapshot, new FrameBudgets(), threads: 4);
        while (!parallel.IsComplete) parallel.RenderStep();
        Assert.Equal(parallel.Film.Radiance, film.Radiance);
        Assert.Contains(film.Termination, t => t == (byte)TerminationCode.Hit); // the check saw real hits
    }

    [Fact]
    public void FilmImageUsesTheHeadlessToneMapping()
    {
        var film = new FilmBuffer(2, 1);
        byte[] bytes = new byte[FilmImage.ByteCount(film)];
        Assert.Equal(6, bytes.Length);
        FilmImage.ToRgb8(film, 1, bytes);
        Assert.All(bytes, b => Assert.Equal(0, b)); // black film → black image
        Assert.Throws<ArgumentException>(() => FilmImage.ToRgb8(film, 1, new byte[5]));
    }

    [Fact]
    public void PixelGridIsEvenAndInsideTheFilm()
    {
        var grid = DebugGeometry.PixelGrid(100, 50, 4, 2);
        Assert.Equal(8, grid.Length);
        Assert.Equal(8, grid.Distinct().Count());
        Assert.Equal((12, 12), grid[0]); // centre of the first 25×25 cell
        Assert.Equal((87, 37), grid[^1]);
        Assert.Empty(DebugGeometry.PixelGrid(100, 50, 0, 3));
    }

    [Fact]
    public void LineListHasEveryChordAndOneNormalPerHit()
    {
        var chain = new[] { new RaySeg(new Double3(0, 0, 0), new Double3(0, 0, -1), 1, 0), new RaySeg(new Double3(0, 0, -1), new Double3(0, 0.1, -2), 2, 0) };
        var rays = new[] { new DebugRay(0, 0, chain, true, new Double3(0, 0.1, -2), new Double3(0, 0, 1)) };
        List<Double3> v = DebugGeometry.LineList(rays, 0.5);
        Assert.Equal(6, v.Count);
        Assert.Equal(new Double3(0, 0.1, -1.5), v[5]);
    }

    [Fact]
    public void EveryAddonNameIsAnExportedPropertyOfItsNode()
    {
        // The contract between the .tscn (which stores C# member names), the mapper and the node classes.
        Assembly addon = typeof(XPrimeRay.Addon.FieldSource3D).Assembly;
        foreach (var (holder, node) in new[] { (typeof(AddonNames.Field), "FieldSource3D"), (typeof(AddonNames.Grid), "FieldGrid3D"), (typeof(AddonNames.Camera), "GrinFilmCamera") })
        {
            Type t = addon.GetType("XPrimeRay.Addon." + node)!;
            foreach (FieldInfo f in holder.GetFields(BindingFlags.Public | BindingFlags.Static).Where(f => f.IsLiteral))
            {
                PropertyInfo? p = t.GetProperty((string)f.GetRawConstantValue()!);
                Assert.True(p is not null && p.GetCustomAttribute<Godot.ExportAttribute>() is not null, $"{node}.{f.GetRawConstantValue()} is not an [Export]");
            }
        }
        foreach (string name in new[] { AddonNames.FieldSource3D, AddonNames.GrinFilmCamera, AddonNames.FieldProbe3D, AddonNames.FilmOverlay2D, AddonNames.RayBundle3D, AddonNames.PerfReadout, AddonNames.FieldGrid3D })
            Assert.NotNull(addon.GetType("XPrimeRay.Addon." + name));
    }

    [Fact]
    public void LiveReaderAsksFilmCamerasForTheirExportsAndCameraProperties()
    {
        var names = LivePropertyNames.ForNode("Camera3D", AddonNames.GrinFilmCamera, spatial: true).ToHashSet();
        Assert.Contains(AddonNames.Camera.FilmWidth, names);
        Assert.Contains("fov", names);
        Assert.Contains("visible", names);
        Assert.Contains("radius", LivePropertyNames.ForResource("SphereMesh"));
    }
}
