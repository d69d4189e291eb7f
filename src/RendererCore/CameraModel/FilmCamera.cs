using System;
using System.Globalization;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// The scene camera's model, chosen once per frame from <see cref="CameraDesc.Model"/>: the one
/// <see cref="ICameraModelProvider"/> the film pipeline holds. A switch per ray picks the model's struct (no virtual
/// dispatch; a ray costs thousands of integration steps, the switch one branch).
/// </summary>
public readonly struct FilmCamera : ICameraModelProvider
{
    /// <summary>Default thin-lens aperture diameter as a fraction of the focus distance (a mild depth of field).</summary>
    public const double DefaultApertureFraction = 0.05;

    private readonly CameraModelKind _kind;
    private readonly PinholeCamera _pinhole;
    private readonly ThinLensCamera _thinLens;
    private readonly FisheyeCamera _fisheye;
    private readonly EquirectangularCamera _equirect;
    private readonly OrthographicCamera _ortho;

    public int Width { get; }
    public int Height { get; }
    public CameraModelKind Kind => _kind;
    /// <summary>True when rays need lens samples (a thin lens with a non-zero aperture).</summary>
    public bool UsesLens { get; }

    /// <exception cref="ArgumentException">The model lacks a setting it needs (<see cref="Problem"/> says which).</exception>
    public FilmCamera(CameraDesc c)
    {
        if (Problem(c) is { } problem) throw new ArgumentException(problem, nameof(c));
        _kind = c.Model; Width = c.Width; Height = c.Height;
        _pinhole = default; _thinLens = default; _fisheye = default; _equirect = default; _ortho = default;
        UsesLens = false;
        switch (c.Model)
        {
            case CameraModelKind.Pinhole: _pinhole = new PinholeCamera(c); break;
            case CameraModelKind.ThinLens:
                double focus = FocusDistance(c)!.Value, aperture = Aperture(c)!.Value;
                _thinLens = new ThinLensCamera(c.WorldFromCamera, c.FovYDegrees, c.Width, c.Height, aperture, focus);
                UsesLens = aperture > 0;
                break;
            case CameraModelKind.FisheyeEquidistant:
            case CameraModelKind.FisheyeEquisolid:
                _fisheye = new FisheyeCamera(c.WorldFromCamera, c.FovYDegrees, c.Width, c.Height, c.Model == CameraModelKind.FisheyeEquisolid);
                break;
            case CameraModelKind.Equirectangular: _equirect = new EquirectangularCamera(c.WorldFromCamera, c.Width, c.Height); break;
            case CameraModelKind.Orthographic: _ortho = new OrthographicCamera(c.WorldFromCamera, ViewHeight(c)!.Value, c.Width, c.Height); break;
            default: throw new ArgumentOutOfRangeException(nameof(c), c.Model, "Unknown camera model.");
        }
    }

    public bool TryGenerateRay(double filmX, double filmY, double lensU, double lensV, out RayState3 ray) => _kind switch
    {
        CameraModelKind.Pinhole => _pinhole.TryGenerateRay(filmX, filmY, lensU, lensV, out ray),
        CameraModelKind.ThinLens => _thinLens.TryGenerateRay(filmX, filmY, lensU, lensV, out ray),
        CameraModelKind.FisheyeEquidistant or CameraModelKind.FisheyeEquisolid => _fisheye.TryGenerateRay(filmX, filmY, lensU, lensV, out ray),
        CameraModelKind.Equirectangular => _equirect.TryGenerateRay(filmX, filmY, lensU, lensV, out ray),
        _ => _ortho.TryGenerateRay(filmX, filmY, lensU, lensV, out ray),
    };

    /// <summary>The thin lens's focus distance: the scene's, else the distance to the camera's lookAt point.</summary>
    public static double? FocusDistance(CameraDesc c) => c.FocusDistance ?? c.TargetDistance;

    /// <summary>The thin lens's aperture diameter: the scene's, else <see cref="DefaultApertureFraction"/> of the focus distance.</summary>
    public static double? Aperture(CameraDesc c) => c.Aperture ?? FocusDistance(c) * DefaultApertureFraction;

    /// <summary>The orthographic window's height: the scene's, else the pinhole's view height at the lookAt distance.</summary>
    public static double? ViewHeight(CameraDesc c) =>
        c.ViewHeight ?? 2 * c.TargetDistance * Math.Tan(c.FovYDegrees * Math.PI / 360);

    /// <summary>What keeps <paramref name="c"/>'s model from being built, with how to fix it; null when it can be.</summary>
    public static string? Problem(CameraDesc c)
    {
        string model = Name(c.Model);
        switch (c.Model)
        {
            case CameraModelKind.ThinLens when FocusDistance(c) is null:
                return "the thinLens camera needs a focus distance: set camera.focusDistance, or aim the camera with camera.lookAt (it then focuses there)";
            case CameraModelKind.Orthographic when ViewHeight(c) is null:
                return "the orthographic camera needs its window height: set camera.viewHeight (world units), or aim the camera with camera.lookAt "
                    + "(the window then matches fovY at the lookAt distance)";
            case CameraModelKind.Pinhole or CameraModelKind.ThinLens when !(c.FovYDegrees > 0 && c.FovYDegrees < 180):
                return string.Create(CultureInfo.InvariantCulture, $"the {model} camera's fovY must lie strictly between 0 and 180 degrees but is {c.FovYDegrees}");
            case CameraModelKind.FisheyeEquidistant or CameraModelKind.FisheyeEquisolid when !(c.FovYDegrees > 0 && c.FovYDegrees <= 360):
                return string.Create(CultureInfo.InvariantCulture, $"the {model} camera's fovY must lie in (0, 360] degrees but is {c.FovYDegrees}");
        }
        return null;
    }

    /// <summary>The scene-file spelling of a model (camera.model, --camera).</summary>
    public static string Name(CameraModelKind kind) => kind switch
    {
        CameraModelKind.Pinhole => "pinhole",
        CameraModelKind.ThinLens => "thinLens",
        CameraModelKind.FisheyeEquidistant => "fisheyeEquidistant",
        CameraModelKind.FisheyeEquisolid => "fisheyeEquisolid",
        CameraModelKind.Equirectangular => "equirectangular",
        _ => "orthographic",
    };

    /// <summary>The model a scene-file or command-line name spells (case-insensitive), or null.</summary>
    public static CameraModelKind? Parse(string name)
    {
        foreach (CameraModelKind k in Enum.GetValues<CameraModelKind>())
            if (string.Equals(Name(k), name, StringComparison.OrdinalIgnoreCase)) return k;
        return null;
    }

    /// <summary>Every model's name, for messages.</summary>
    public static string Names => string.Join(", ", Array.ConvertAll(Enum.GetValues<CameraModelKind>(), Name));
}
