using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Images;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>DirectionalLight3D → <see cref="LightDesc"/>; OmniLight3D → <see cref="PointLightDesc"/>; WorldEnvironment → <see cref="BackgroundDesc"/>.</summary>
internal static class GodotEnvironmentMapping
{
    /// <summary>Godot's default clear colour (project setting rendering/environment/defaults/default_clear_color).</summary>
    private static readonly GodotColor DefaultClearColor = new(0.3, 0.3, 0.3);

    /// <summary>A directional light shines along its node's −Z axis.</summary>
    public static LightDesc Light(GodotNode node, Affine3 world, string owner, Action<string> warn)
    {
        var p = node.Properties;
        Double3 dir = world.TransformVector(new Double3(0, 0, -1));
        if (!(dir.Length() > 0)) { warn($"{owner}: the light's transform is degenerate; using the default direction"); dir = new LightDesc().Direction; }
        return new LightDesc
        {
            Direction = dir.Normalized(),
            Color = GodotColorSpace.ToLinear(GodotValues.Color(p, "light_color", new GodotColor(1, 1, 1), owner, warn)),
            Intensity = GodotValues.Number(p, "light_energy", 1, owner, warn),
        };
    }

    /// <summary>
    /// OmniLight3D → <see cref="PointLightDesc"/> at the node's origin, with Godot's own attenuation: light_energy the
    /// intensity, omni_range the range (Godot's default 5) and omni_attenuation the decay (default 1), both entering
    /// (1 − (r/range)⁴)²·r^−decay as in the engine's shaders.
    /// </summary>
    public static PointLightDesc OmniLight(GodotNode node, Affine3 world, string owner, Action<string> warn)
    {
        var p = node.Properties;
        double range = GodotValues.Number(p, "omni_range", 5, owner, warn);
        if (!(range > 0)) { warn($"{owner}: omni_range {range} is not positive; using Godot's default 5"); range = 5; }
        double decay = GodotValues.Number(p, "omni_attenuation", 1, owner, warn);
        if (!(decay >= 0)) { warn($"{owner}: omni_attenuation {decay} is negative; using Godot's default 1"); decay = 1; }
        double energy = GodotValues.Number(p, "light_energy", 1, owner, warn);
        if (!(energy >= 0)) { warn($"{owner}: light_energy {energy} is negative; using 0"); energy = 0; }
        return new PointLightDesc
        {
            Position = world.TransformPoint(default),
            Color = GodotColorSpace.ToLinear(GodotValues.Color(p, "light_color", new GodotColor(1, 1, 1), owner, warn)),
            Intensity = energy,
            Range = range,
            Decay = decay,
        };
    }

    /// <summary>
    /// The scene's light with its OmniLight3Ds as point lights. A scene with omni lights and no DirectionalLight3D has no
    /// directional light (intensity 0), as in the engine; one with neither keeps the default light so it is not black.
    /// Where point lights cannot be rendered (<paramref name="refusal"/> says why) each omni light is warned about and skipped.
    /// </summary>
    public static LightDesc WithOmniLights(LightDesc? directional, IReadOnlyList<(string Owner, GodotNode Node, Affine3 World)> omni,
        string? refusal, Action<string> warn)
    {
        if (omni.Count == 0) return directional ?? new LightDesc();
        if (refusal is not null)
        {
            foreach (var (owner, _, _) in omni)
                warn($"{owner}: point lights cannot be rendered here ({refusal}, so no shadow ray starts at a surface); it is skipped — light the scene with a DirectionalLight3D");
            return directional ?? new LightDesc();
        }
        var points = new List<PointLightDesc>(omni.Count);
        foreach (var (owner, node, world) in omni) points.Add(OmniLight(node, world, owner, warn));
        return (directional ?? new LightDesc { Intensity = 0 }) with { Points = points };
    }

    /// <summary>Clear-colour and custom-colour backgrounds become solid colours; a panorama sky becomes an equirect background.</summary>
    public static BackgroundDesc Background(GodotNode node, string owner, Action<string> warn)
    {
        if (node.Get("environment") is not GodotResource env)
        {
            warn($"{owner}: no Environment resource; using the default background");
            return new BackgroundDesc();
        }
        var p = env.Properties;
        string who = $"{owner} (Environment)";
        int mode = GodotValues.Integer(p, "background_mode", 0, who, warn);
        double energy = GodotValues.Number(p, "background_energy_multiplier", 1, who, warn);
        switch (mode)
        {
            case 0:
                return new BackgroundDesc { Kind = BackgroundKind.Solid, Color = GodotColorSpace.ToLinear(DefaultClearColor), Intensity = energy };
            case 1:
                GodotColor c = GodotValues.Color(p, "background_color", new GodotColor(0, 0, 0), who, warn);
                return new BackgroundDesc { Kind = BackgroundKind.Solid, Color = GodotColorSpace.ToLinear(c), Intensity = energy };
            case 2:
                return Sky(p, energy, who, warn);
            default:
                warn($"{who}: background_mode {mode} (canvas or camera feed) is not supported; using the default celestial background");
                return new BackgroundDesc();
        }
    }

    /// <summary>
    /// Environment.sky_rotation (Euler angles in radians) as <see cref="BackgroundDesc.WorldFromSky"/>. Godot 4 turns it
    /// into the sky orientation with Basis.from_euler in its default order EULER_ORDER_YXZ, the matrix Ry·Rx·Rz (Z applied
    /// first, then X, then Y; Node3D.rotation uses the same order), and its sky shaders look the sky up along
    /// orientation⁻¹·(world direction), the same sense as WorldFromSky. Godot's order differs from the scene format's
    /// Euler XYZ, so the matrix is composed here rather than passed through as angles.
    /// </summary>
    internal static Affine3 SkyOrientation(Double3 radians) =>
        Affine3.RotationY(radians.Y).Compose(Affine3.RotationX(radians.X)).Compose(Affine3.RotationZ(radians.Z));

    /// <summary>
    /// A Sky with a PanoramaSkyMaterial whose texture file <see cref="ImageLoader"/> decodes → equirect background
    /// (<see cref="Panorama"/>). Other sky materials, or an image that cannot be loaded, are reported and replaced by the
    /// default background.
    /// </summary>
    private static BackgroundDesc Sky(IReadOnlyDictionary<string, object?> env, double energy, string who, Action<string> warn)
    {
        if (env.GetValueOrDefault("sky") is not GodotResource sky || sky.Get("sky_material") is not GodotResource material)
        {
            warn($"{who}: background_mode is sky but there is no Sky with a sky_material; using the default celestial background");
            return new BackgroundDesc();
        }
        string at = $"{who} ({material.Type})";
        if (material.Type != "PanoramaSkyMaterial")
        {
            warn($"{at}: only PanoramaSkyMaterial skies are rendered; using the default celestial background");
            return new BackgroundDesc();
        }
        return Panorama(material.Get("panorama"), SkyOrientation(GodotValues.Vector(env, "sky_rotation", default, who, warn)),
            energy * GodotValues.Number(material.Properties, "energy_multiplier", 1, at, warn), out string? problem)
            ?? Fallback($"{at}: {problem}; using the default celestial background", warn);
    }

    /// <summary>
    /// A panorama texture as an equirect background (Godot's panorama and the renderer's equirect both put the image's
    /// centre column at −Z, top row at +Y); null, with what went wrong, when it names no file <see cref="ImageLoader"/>
    /// decodes. Shared by the WorldEnvironment sky and MetricSource3D's far-side sky.
    /// </summary>
    internal static BackgroundDesc? Panorama(object? texture, Affine3 worldFromSky, double intensity, out string? problem)
    {
        problem = null;
        if (texture is not GodotResource t || (t.ResolvedPath ?? t.Path) is not { } file)
        {
            problem = "the panorama has no texture file";
            return null;
        }
        LinearRgbImage image;
        try { image = ImageLoader.Load(file); }
        catch (ImageLoadException e)
        {
            problem = $"the panorama {t.Path ?? file} cannot be loaded ({e.Message})";
            return null;
        }
        return new BackgroundDesc
        {
            Kind = BackgroundKind.Equirect,
            WorldFromSky = worldFromSky,
            ImagePixels = image.Pixels,
            ImageWidth = image.Width,
            ImageHeight = image.Height,
            Intensity = intensity,
        };
    }

    private static BackgroundDesc Fallback(string message, Action<string> warn)
    {
        warn(message);
        return new BackgroundDesc();
    }
}
