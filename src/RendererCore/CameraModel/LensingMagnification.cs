using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// A film point's lensing magnification through any transport, from a ray bundle (as DNGR traces one): four rays at
/// film offsets ±h along x and y are launched and followed to their ends; the magnification is the ratio of the solid
/// angle their launch directions span at the camera to the solid angle their end directions span on the sky,
/// μ = dΩ_camera / dΩ_sky (each the cross product of the central differences of unit directions). A point star seen at
/// that film point is μ times brighter than unlensed; 1 in flat space. Central differences make the estimate O(h²).
/// The renderer's own bundle (<see cref="Film.Footprints.RayBundle"/>, whose <see cref="Film.Footprints.SkyFootprint.Magnification"/>
/// weights star splats) uses two forward neighbours instead, at 3× a ray's transport rather than 5×; this four-ray
/// form is the reference it is tested beside.
/// </summary>
public static class LensingMagnification
{
    /// <summary>
    /// μ at film point (<paramref name="filmX"/>, <paramref name="filmY"/>) with bundle half-width <paramref name="h"/>
    /// pixels; false when any ray of the bundle fails to escape (it ends on a horizon, geometry or a step limit) or the
    /// camera has no ray there.
    /// </summary>
    public static bool TryMeasure<TTransport, TCamera>(in TTransport transport, in TCamera camera, double filmX, double filmY, double h, out double magnification)
        where TTransport : struct, IRayTransport where TCamera : struct, ICameraModelProvider
    {
        magnification = double.NaN;
        if (!End(transport, camera, filmX + h, filmY, out Double3 l1, out Double3 e1) || !End(transport, camera, filmX - h, filmY, out Double3 l2, out Double3 e2)
            || !End(transport, camera, filmX, filmY + h, out Double3 l3, out Double3 e3) || !End(transport, camera, filmX, filmY - h, out Double3 l4, out Double3 e4))
            return false;
        double camera2 = Double3.Cross(l1 - l2, l3 - l4).Length();
        double sky = Double3.Cross(e1 - e2, e3 - e4).Length();
        if (!(sky > 0)) return false;
        magnification = camera2 / sky;
        return true;
    }

    private static bool End<TTransport, TCamera>(in TTransport transport, in TCamera camera, double x, double y, out Double3 launch, out Double3 end)
        where TTransport : struct, IRayTransport where TCamera : struct, ICameraModelProvider
    {
        launch = end = default;
        if (!camera.TryGenerateRay(x, y, 0.5, 0.5, out RayState3 ray)) return false;
        var sink = new Discard();
        TransportResult r = transport.Advance(ray, ref sink);
        if (r.Termination != TerminationCode.Escaped) return false;
        launch = ray.Direction.Normalized();
        end = r.Final.Direction.Normalized();
        return true;
    }

    /// <summary>Takes every segment and keeps none: only the ray's end matters here.</summary>
    private struct Discard : ISegmentSink
    {
        public bool Accept(in RaySeg segment) => true;
    }
}
