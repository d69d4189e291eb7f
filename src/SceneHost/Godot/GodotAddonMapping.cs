using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using F = XPrimeRay.SceneHost.Godot.AddonNames.Field;
using K = XPrimeRay.SceneHost.Godot.AddonNames.Camera;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// The addon's nodes → core descriptions. Missing exports take the core's defaults, which are also the
/// nodes' initial values, so a .tscn (which omits defaults) and a live node read the same.
/// </summary>
internal static class GodotAddonMapping
{
    private static readonly FieldSourceDesc FieldDefaults = new();
    private static readonly CameraDesc CameraDefaults = new();
    private static readonly RenderSettingsDesc RenderDefaults = new();

    public static FieldSourceDesc Field(GodotNode node, string path, Affine3 world, string owner, Action<string> warn)
    {
        var p = node.Properties;
        FieldFlags flags = FieldFlags.None;
        if (!GodotValues.Flag(p, F.Enabled, true, owner, warn)) flags |= FieldFlags.Disabled;
        if (GodotValues.Flag(p, F.SlabY, false, owner, warn)) flags |= FieldFlags.SlabY;
        string? expression = GodotValues.Text(p, F.Expression, FieldDefaults.Expression, owner, warn);
        return new FieldSourceDesc
        {
            Path = path,
            Model = GodotValues.Enum(p, F.Model, FieldDefaults.Model, owner, warn),
            Shape = GodotValues.Enum(p, F.Shape, FieldDefaults.Shape, owner, warn),
            Curve = GodotValues.Enum(p, F.Curve, FieldDefaults.Curve, owner, warn),
            A = GodotValues.Number(p, F.A, FieldDefaults.A, owner, warn),
            B = GodotValues.Number(p, F.B, FieldDefaults.B, owner, warn),
            C = GodotValues.Number(p, F.C, FieldDefaults.C, owner, warn),
            RInner = GodotValues.Number(p, F.RInner, FieldDefaults.RInner, owner, warn),
            ROuter = GodotValues.Number(p, F.ROuter, FieldDefaults.ROuter, owner, warn),
            Amplitude = GodotValues.Number(p, F.Amplitude, FieldDefaults.Amplitude, owner, warn),
            ProfileRadius = GodotValues.Number(p, F.ProfileRadius, FieldDefaults.ProfileRadius, owner, warn),
            Expression = string.IsNullOrEmpty(expression) ? null : expression,
            Flags = flags,
            WorldFromLocal = world,
        };
    }

    public static int GridResolution(GodotNode node, string owner, Action<string> warn)
    {
        int r = GodotValues.Integer(node.Properties, AddonNames.Grid.Resolution, RenderDefaults.FieldGridResolution, owner, warn);
        if (r >= 2) return r;
        warn($"{owner}: Resolution must be at least 2; using {RenderDefaults.FieldGridResolution}");
        return RenderDefaults.FieldGridResolution;
    }

    /// <summary>
    /// The rendering camera: the first GrinFilmCamera by node path, else the Camera3D marked current, else
    /// the first Camera3D. Film size and render settings come from the GrinFilmCamera when there is one.
    /// </summary>
    public static (CameraDesc, RenderSettingsDesc) CameraAndSettings(List<(string Path, GodotNode Node, Affine3 World, bool Film)> cameras, Action<string> warn)
    {
        if (cameras.Count == 0)
        {
            // A wormhole's far scene is seen through the main scene's camera: it needs none of its own.
            if (!GodotWormholeMapping.ReadingFarScene) warn("no Camera3D in the scene; using the default camera at the origin looking down -Z");
            return (CameraDefaults, RenderDefaults);
        }
        int pick = cameras.FindIndex(c => c.Film);
        if (pick < 0) pick = cameras.FindIndex(c => c.Node.Get("current") is true);
        if (pick < 0) pick = 0;
        var (path, node, world, film) = cameras[pick];
        if (cameras.FindAll(c => c.Film).Count > 1) warn($"several GrinFilmCamera nodes; rendering from {path}");
        string owner = $"{path} ({node.Kind})";
        var p = node.Properties;
        int width = film ? GodotValues.Integer(p, K.FilmWidth, CameraDefaults.Width, owner, warn) : CameraDefaults.Width;
        int height = film ? GodotValues.Integer(p, K.FilmHeight, CameraDefaults.Height, owner, warn) : CameraDefaults.Height;
        if (width <= 0 || height <= 0)
        {
            warn($"{owner}: film size {width}x{height} must be positive; using {CameraDefaults.Width}x{CameraDefaults.Height}");
            (width, height) = (CameraDefaults.Width, CameraDefaults.Height);
        }
        var camera = new CameraDesc
        {
            WorldFromCamera = Orthonormal(world),
            Model = Projection(p, owner, warn),
            FovYDegrees = VerticalFov(p, width, height, owner, warn),
            ViewHeight = OrthogonalHeight(p, width, height, owner, warn),
            Width = width,
            Height = height,
            SamplesPerPixel = Math.Max(1, film ? GodotValues.Integer(p, K.SamplesPerPixel, CameraDefaults.SamplesPerPixel, owner, warn) : 1),
        };
        return (camera, film ? Settings(p, owner, warn) : RenderDefaults);
    }

    private static RenderSettingsDesc Settings(IReadOnlyDictionary<string, object?> p, string owner, Action<string> warn)
    {
        RenderSettingsDesc d = RenderDefaults;
        return d with
        {
            Transport = GodotValues.Enum(p, K.Transport, d.Transport, owner, warn),
            Integrator = GodotValues.Enum(p, K.Integrator, d.Integrator, owner, warn),
            Tolerance = GodotValues.Number(p, K.Tolerance, d.Tolerance, owner, warn),
            StepLength = GodotValues.Number(p, K.StepLength, d.StepLength, owner, warn),
            MinStepLength = GodotValues.Number(p, K.MinStepLength, d.MinStepLength, owner, warn),
            MaxStepLength = GodotValues.Number(p, K.MaxStepLength, d.MaxStepLength, owner, warn),
            CollisionEveryNSteps = Math.Max(1, GodotValues.Integer(p, K.CollisionEveryNSteps, d.CollisionEveryNSteps, owner, warn)),
            MaxSteps = Math.Max(1, GodotValues.Integer(p, K.MaxSteps, d.MaxSteps, owner, warn)),
            EscapeRadius = GodotValues.Number(p, K.EscapeRadius, d.EscapeRadius, owner, warn),
            Exposure = GodotValues.Number(p, K.Exposure, d.Exposure, owner, warn),
            Seed = (ulong)Math.Max(0, GodotValues.Integer(p, K.Seed, (int)d.Seed, owner, warn)),
            BendBeta = GodotValues.Number(p, K.BendBeta, d.BendBeta, owner, warn),
            BendGamma = GodotValues.Number(p, K.BendGamma, d.BendGamma, owner, warn),
            BendScale = GodotValues.Number(p, K.BendScale, d.BendScale, owner, warn),
        };
    }

    /// <summary>Camera3D.fov is vertical under keep_aspect = KEEP_HEIGHT (1, the default) and horizontal under KEEP_WIDTH (0).</summary>
    private static double VerticalFov(IReadOnlyDictionary<string, object?> p, int width, int height, string owner, Action<string> warn)
    {
        double fov = GodotValues.Number(p, "fov", 75, owner, warn);
        if (!(fov > 0 && fov < 180)) { warn($"{owner}: fov {fov} is outside (0, 180); using 75"); fov = 75; }
        if (GodotValues.Integer(p, "keep_aspect", 1, owner, warn) != 0) return fov;
        double halfX = fov * Math.PI / 360;
        return 360 / Math.PI * Math.Atan(Math.Tan(halfX) * height / width);
    }

    /// <summary>Camera3D.projection: PROJECTION_PERSPECTIVE (0) and PROJECTION_ORTHOGONAL (1) map to camera models.</summary>
    private static CameraModelKind Projection(IReadOnlyDictionary<string, object?> p, string owner, Action<string> warn)
    {
        switch (GodotValues.Integer(p, "projection", 0, owner, warn))
        {
            case 0: return CameraModelKind.Pinhole;
            case 1: return CameraModelKind.Orthographic;
            case 2:
                warn($"{owner}: the frustum projection (an off-axis perspective) has no camera model here; rendering as perspective");
                return CameraModelKind.Pinhole;
            case int other:
                warn($"{owner}: projection {other} is not a Camera3D projection (0 perspective, 1 orthogonal, 2 frustum); rendering as perspective");
                return CameraModelKind.Pinhole;
        }
    }

    /// <summary>
    /// An orthogonal Camera3D's window height: its size (default 1 m) spans the height under keep_aspect = KEEP_HEIGHT
    /// and the width under KEEP_WIDTH. Null for the other projections (their size does not apply).
    /// </summary>
    private static double? OrthogonalHeight(IReadOnlyDictionary<string, object?> p, int width, int height, string owner, Action<string> warn)
    {
        if (GodotValues.Integer(p, "projection", 0, owner, warn) != 1) return null;
        double size = GodotValues.Number(p, "size", 1, owner, warn);
        if (!(size > 0)) { warn($"{owner}: orthogonal size {size} must be positive; using 1"); size = 1; }
        return GodotValues.Integer(p, "keep_aspect", 1, owner, warn) != 0 ? size : size * height / width;
    }

    /// <summary>Rotation and position only: a scaled camera node does not scale the view in Godot.</summary>
    private static Affine3 Orthonormal(Affine3 m)
    {
        Double3 z = m.Column(2).Normalized();
        Double3 x = Double3.Cross(m.Column(1), z).Normalized();
        var y = Double3.Cross(z, x);
        return Affine3.FromColumns(x, y, z, m.T);
    }
}
