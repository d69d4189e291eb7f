using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Tests.CameraModel;

/// <summary>A camera placed off the origin and turned, so no test passes by the camera axes happening to be the world's.</summary>
internal static class CameraTestFrames
{
    public static Affine3 Turned => Affine3.FromTrs(new Double3(1, -2, 3), new Double3(20, -35, 10), Double3.One);

    /// <summary>A world direction's (right, up, forward) components in a camera transform's axes.</summary>
    public static Double3 Local(Affine3 m, Double3 world)
    {
        Double3 d = world.Normalized();
        Double3 right = m.TransformVector(Double3.UnitX).Normalized(), up = m.TransformVector(Double3.UnitY).Normalized();
        Double3 forward = -m.TransformVector(Double3.UnitZ).Normalized();
        return new Double3(Double3.Dot(d, right), Double3.Dot(d, up), Double3.Dot(d, forward));
    }
}
