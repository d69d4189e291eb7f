using XPrimeRay.RendererCore.CameraModel;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>The film → ray maps a camera can use (scene key <c>camera.model</c>).</summary>
public enum CameraModelKind
{
    /// <summary>Perspective through a point: tan of the angle off axis is linear in film position.</summary>
    Pinhole,
    /// <summary>Perspective through a disk aperture focused on a plane: depth of field.</summary>
    ThinLens,
    /// <summary>Fisheye whose film radius is linear in the angle off axis (r = f θ).</summary>
    FisheyeEquidistant,
    /// <summary>Fisheye that keeps solid angle proportional to film area (r = 2 f sin(θ/2)).</summary>
    FisheyeEquisolid,
    /// <summary>The whole sky: film x is longitude (360°), film y latitude (180°).</summary>
    Equirectangular,
    /// <summary>Parallel rays along the view axis from a film-sized window.</summary>
    Orthographic,
}
