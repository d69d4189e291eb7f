using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>DirectionalLight3D → <see cref="LightDesc"/>; WorldEnvironment → <see cref="BackgroundDesc"/>.</summary>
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

    /// <summary>Clear-colour and custom-colour backgrounds become solid colours; a sky is reported and replaced.</summary>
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
            default:
                warn($"{who}: background_mode {mode} (sky, canvas or camera feed) is not supported; using the default celestial background");
                return new BackgroundDesc();
        }
    }
}
