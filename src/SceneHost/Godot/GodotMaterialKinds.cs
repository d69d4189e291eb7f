using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// Which of our material kinds a StandardMaterial3D is (docs/GODOT.md, "Materials"). Explicit metadata on the material
/// wins: <c>xprimeray_kind</c> ("diffuse", "mirror", "dielectric", "emissive") and, for a dielectric,
/// <c>xprimeray_ior</c>. Otherwise the kind is read off Godot's properties: emission on a black albedo is emissive,
/// metallic 1 with roughness 0 is a mirror, anything else diffuse (with its emission added). Godot has no index of
/// refraction, so transparency or screen-space refraction alone cannot make glass: that, and a partly metallic or rough
/// metal, is shaded diffuse with a warning saying how to get the intended kind.
/// </summary>
public static class GodotMaterialKinds
{
    /// <summary>Metadata key (stored as <c>metadata/xprimeray_kind</c>) naming the kind explicitly.</summary>
    public const string KindKey = "metadata/xprimeray_kind";
    /// <summary>Metadata key of a dielectric's index of refraction.</summary>
    public const string IorKey = "metadata/xprimeray_ior";

    /// <summary>Godot property names this rule reads (the live reader asks the engine for them).</summary>
    public static readonly string[] Properties = ["metallic", "roughness", "transparency", "refraction_enabled", KindKey, IorKey];

    /// <summary><paramref name="m"/> (albedo and emission already read) with the kind the rule gives it.</summary>
    public static MaterialDesc Apply(MaterialDesc m, IReadOnlyDictionary<string, object?> p, bool emissionEnabled, string who, Action<string> warn)
    {
        string? explicitKind = GodotValues.Text(p, KindKey, null, who, warn);
        if (explicitKind is not null) return Explicit(m, p, explicitKind, who, warn);
        if (p.ContainsKey(IorKey))
            warn($"{who}: {IorKey} applies only with {KindKey} = \"dielectric\"; add it to render the material as glass, or remove the index");
        double metallic = GodotValues.Number(p, "metallic", 0, who, warn), roughness = GodotValues.Number(p, "roughness", 1, who, warn);
        bool transparent = GodotValues.Integer(p, "transparency", 0, who, warn) != 0 || GodotValues.Flag(p, "refraction_enabled", false, who, warn);
        if (transparent)
            warn($"{who}: transparency and refraction are not rendered from Godot's settings (a StandardMaterial3D has no index of refraction); "
                + $"the surface is shaded as {(metallic >= 1 && roughness == 0 ? "a mirror" : "opaque diffuse")}. Set metadata {KindKey} = \"dielectric\" "
                + $"and {IorKey} = 1.5 (say) to render it as glass");
        if (metallic >= 1 && roughness == 0) return m with { Kind = MaterialKind.Mirror, Emission = default };
        if (metallic > 0)
            warn($"{who}: metallic {metallic:G4} with roughness {roughness:G4} has no counterpart here (only metallic 1 with roughness 0 maps to a mirror); "
                + "the surface is shaded diffuse");
        if (emissionEnabled && IsBlack(m.BaseColor) && !IsBlack(m.Emission)) return m with { Kind = MaterialKind.Emissive };
        return m;
    }

    private static MaterialDesc Explicit(MaterialDesc m, IReadOnlyDictionary<string, object?> p, string kind, string who, Action<string> warn)
    {
        switch (kind.Trim().ToLowerInvariant())
        {
            case "diffuse":
                NoIor(p, kind, who, warn);
                return m;
            case "mirror":
                NoIor(p, kind, who, warn);
                return m with { Kind = MaterialKind.Mirror, Emission = default };
            case "emissive":
                NoIor(p, kind, who, warn);
                return m with { Kind = MaterialKind.Emissive, BaseColor = default };
            case "dielectric":
            {
                double ior = GodotValues.Number(p, IorKey, MaterialDesc.DefaultIor, who, warn);
                if (!(ior > 0))
                {
                    warn($"{who}: {IorKey} must be a positive number (got {ior:G6}); using {MaterialDesc.DefaultIor}");
                    ior = MaterialDesc.DefaultIor;
                }
                return m with { Kind = MaterialKind.Dielectric, Ior = ior, BaseColor = new MaterialDesc().BaseColor, Emission = default };
            }
            default:
                warn($"{who}: {KindKey} \"{kind}\" is not a material kind (diffuse, mirror, dielectric, emissive); the surface is shaded diffuse");
                return m;
        }
    }

    private static void NoIor(IReadOnlyDictionary<string, object?> p, string kind, string who, Action<string> warn)
    {
        if (p.ContainsKey(IorKey)) warn($"{who}: {IorKey} does not apply to a {kind} material (only to \"dielectric\"); it is ignored — remove it");
    }

    /// <summary>True when <paramref name="c"/> is black (no channel above 0).</summary>
    internal static bool IsBlack(Double3 c) => c.X <= 0 && c.Y <= 0 && c.Z <= 0;
}
