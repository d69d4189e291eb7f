using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Scheduler;

/// <summary>Tiny scenes for the scheduler, backend and orchestrator tests, and a bit-exact film comparison.</summary>
internal static class OrchestrationScenes
{
    public const int Width = 32, Height = 18;

    /// <summary>A Luneburg lens in front of a checkered floor and a ball: bent rays, hits and escapes in one frame.</summary>
    public static SceneDescription Lens(int spp, ulong seed = 7) => new()
    {
        Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0, 0.5, 4)), Width = Width, Height = Height, SamplesPerPixel = spp },
        Fields = [new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 0.8, WorldFromLocal = Affine3.Translation(new Double3(0, 0.5, 1)) }],
        Primitives =
        [
            new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 1 },
            new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0.5, 0.4, -1), default, new Double3(0.4, 0.4, 0.4)) },
        ],
        Materials = [new MaterialDesc(), new MaterialDesc { Name = "checker", CheckerColor = new Double3(0.1, 0.1, 0.1), CheckerScale = 0.25 }],
        Render = new RenderSettingsDesc { StepLength = 0.05, Seed = seed },
    };

    /// <summary>The lens alone: nothing to hit, so every band is a no-hit and no-candidate band.</summary>
    public static SceneDescription Empty(int spp) => Lens(spp) with { Primitives = [] };

    /// <summary>One small ball low in the frame, no fields: the upper rows see only sky.</summary>
    public static SceneDescription SmallBall() => Lens(1) with
    {
        Fields = [],
        Primitives = [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0, -0.4, 0), default, new Double3(0.3, 0.3, 0.3)) }],
    };

    /// <summary>Asserts two films are bit-identical in radiance, every AOV, sample counts and valid rows.</summary>
    public static void AssertIdentical(FilmBuffer expected, FilmBuffer actual)
    {
        Assert.Equal((expected.Width, expected.Height), (actual.Width, actual.Height));
        Assert.Equal(expected.Radiance, actual.Radiance);
        Assert.Equal(expected.Termination, actual.Termination);
        Assert.Equal(expected.HitDistance, actual.HitDistance);
        Assert.Equal(expected.Normal, actual.Normal);
        Assert.Equal(expected.InstanceId, actual.InstanceId);
        Assert.Equal(expected.StepCount, actual.StepCount);
        Assert.Equal(expected.SampleCount, actual.SampleCount);
        Assert.Equal(expected.RadianceSum, actual.RadianceSum);
        Assert.Equal(expected.RowsDone, actual.RowsDone);
    }
}

/// <summary>Synchronous IProgress (Progress&lt;T&gt; posts to the thread pool, which would race the assertions).</summary>
internal sealed class SyncProgress<T>(Action<T> report) : IProgress<T>
{
    public void Report(T value) => report(value);
}
