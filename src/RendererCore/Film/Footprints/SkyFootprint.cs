using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// What one film sample sees of the sky, from its ray bundle (<see cref="RayBundle"/>): how the unit end direction
/// changes per film pixel along x and y (the bundle's Jacobian), the sky solid angle one square pixel covers there,
/// and the box side (pixels) the sample stands for. The default value is no footprint (lookups fall back to the centre ray).
/// </summary>
public readonly struct SkyFootprint
{
    /// <summary>∂(end direction)/∂(film x) and ∂/∂(film y), per pixel.</summary>
    public readonly Double3 Dx, Dy;
    /// <summary>Sky solid angle per square pixel at this film point (steradians): |Dx × Dy|, the camera's pixel solid angle over μ.</summary>
    public readonly double SkySolidAngle;
    /// <summary>Lensing magnification μ = dΩ_camera / dΩ_sky of a point star seen here (1 in flat space).</summary>
    public readonly double Magnification;
    /// <summary>Side, in pixels, of the film box one sample stands for (1 at one sample per pixel, ½ above: a quarter of the pixel, whatever the count, so samples do not depend on the frame's spp); 0: no footprint.</summary>
    public readonly double Scale;

    public SkyFootprint(Double3 dx, Double3 dy, double skySolidAngle, double magnification, double scale)
    {
        Dx = dx; Dy = dy; SkySolidAngle = skySolidAngle; Magnification = magnification; Scale = scale;
    }

    public bool IsValid => Scale > 0;

    /// <summary>The same footprint with its axes seen in a rotated frame (<paramref name="worldFromFrame"/> a rotation, the frame's axes in world space).</summary>
    public SkyFootprint Rotated(in Affine3 worldFromFrame) =>
        new(worldFromFrame.TransposeTransformVector(Dx), worldFromFrame.TransposeTransformVector(Dy), SkySolidAngle, Magnification, Scale);
}
