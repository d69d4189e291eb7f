using System;
using System.Diagnostics;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.MeshRendering;

/// <summary>The bundled mesh-lens scene: mesh objects reach the renderer and are hit through the lens.</summary>
public class MeshLensSceneTests
{
    private readonly ITestOutputHelper _log;

    public MeshLensSceneTests(ITestOutputHelper log) { _log = log; }

    [Fact]
    public void MeshObjectsBecomeInstancesOfOneSharedBlasWithTheFilesMaterial()
    {
        SceneDescription scene = SceneLoading.Load(BundledScenes.Scene("mesh-lens"));
        MeshDesc mesh = Assert.Single(scene.Meshes);                   // two objects, one file: one BLAS
        Assert.Equal(1024, mesh.Mesh.TriangleCount);
        Assert.Equal(["objects/torus", "objects/torus2"], scene.MeshInstances.Select(m => m.Path));
        MaterialDesc copper = scene.Materials[scene.MeshInstances[0].MaterialIndex];
        Assert.Equal(0.85, copper.BaseColor.X, 6);                       // Kd from torus.mtl
        Assert.Equal(scene.MeshInstances[0].MaterialIndex, scene.MeshInstances[1].MaterialIndex);
    }

    [Fact]
    public void TorusIsHitDirectlyAndThroughTheLensWithRefinement()
    {
        SceneDescription scene = SceneLoading.Load(BundledScenes.Scene("mesh-lens")) with { Camera = new CameraDesc() };
        scene = scene with { Camera = SceneLoading.Load(BundledScenes.Scene("mesh-lens")).Camera with { Width = 160, Height = 90 } };
        var clock = Stopwatch.StartNew();
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 2 }, new RenderStats());
        long ms = clock.ElapsedMilliseconds;
        RefinementCounters r = film.Refinement;
        _log.WriteLine($"160x90 in {ms} ms: refined {r.Refined} segments, {r.SubChords} sub-chords, {r.RetraceSteps} re-trace steps, " +
            $"{r.BudgetFallbacks} budget fallbacks, {r.Unresolved} unresolved");
        int meshPixels = film.PrimitiveId.Count(p => p >= 0);
        Assert.True(meshPixels > 200, $"only {meshPixels} pixels see the torus");
        // Rays that went through the lens and then hit the mesh: curved paths end on triangles.
        int curvedMeshHits = Enumerable.Range(0, film.PrimitiveId.Length).Count(p => film.PrimitiveId[p] >= 0 && film.StepCount[p] > 2);
        Assert.True(curvedMeshHits > 50, $"only {curvedMeshHits} lensed mesh hits");
        Assert.True(r.Refined > 0);
        Assert.Equal(0, r.BudgetFallbacks);
        // Barycentrics of mesh hits are inside the triangle.
        for (int p = 0; p < film.PrimitiveId.Length; p++)
        {
            if (film.PrimitiveId[p] < 0) continue;
            float b1 = film.Barycentrics[2 * p], b2 = film.Barycentrics[2 * p + 1];
            Assert.True(b1 >= -1e-6 && b2 >= -1e-6 && b1 + b2 <= 1 + 1e-6, $"barycentrics ({b1}, {b2})");
        }
    }
}
