using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.CameraModel;

public class LensingMagnificationTests
{
    /// <summary>Carries every ray unchanged: flat space, where a bundle's end directions are its launch directions.</summary>
    private readonly struct Straight : IRayTransport
    {
        public TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink =>
            new() { Termination = TerminationCode.Escaped, Final = start };
    }

    /// <summary>Without lensing μ = 1 for every model, whatever its own film-to-sky distortion (which cancels in the ratio). Tolerance: rounding, 1e-9.</summary>
    [Theory]
    [InlineData(CameraModelKind.Pinhole)]
    [InlineData(CameraModelKind.FisheyeEquisolid)]
    [InlineData(CameraModelKind.Equirectangular)]
    public void FlatSpaceHasUnitMagnification(CameraModelKind model)
    {
        var camera = new FilmCamera(new CameraDesc { Model = model, FovYDegrees = 120, Width = 64, Height = 48, WorldFromCamera = CameraTestFrames.Turned });
        Assert.True(LensingMagnification.TryMeasure(new Straight(), camera, 13.2, 30.7, 0.05, out double mu));
        Assert.Equal(1, mu, 9);
    }
}
