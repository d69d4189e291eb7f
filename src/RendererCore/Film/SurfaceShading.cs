using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film.Footprints;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// Lambert under the lights plus ambient, plus emission; each light's direct term is scaled by its visibility from the
/// point (its shadow ray's verdict, 1 where shadows are not traced), a point light's also by 1/r².
/// </summary>
public static class SurfaceShading
{
    /// <summary>Outgoing radiance at a hit; <paramref name="normal"/> is the unit normal facing the incoming ray.</summary>
    public static Double3 Shade(MaterialTable materials, int material, LightDesc light, Double3 position, Double3 normal) =>
        Shade(materials, material, light, position, normal, false, default);

    /// <summary>
    /// As above at a point with texture coordinates (meshes with UVs): the material's base-colour and emissive
    /// textures, when present, multiply its base colour and emission there (bilinear, wrapping). With a
    /// <paramref name="footprint"/> the textures and the checker are averaged over it (<see cref="TextureSampling.Filtered"/>,
    /// <see cref="FilteredChecker"/>).
    /// </summary>
    public static Double3 Shade(MaterialTable materials, int material, LightDesc light, Double3 position, Double3 normal,
        bool hasUv, (double U, double V) uv, double visibility = 1, in SurfaceFootprint footprint = default)
    {
        double diffuse = Math.Max(0, -Double3.Dot(normal, light.Direction.Normalized()));
        return Shade(materials, material, position, hasUv, uv, light.Color * (light.Intensity * diffuse * visibility), light.Ambient, in footprint);
    }

    /// <summary>
    /// Outgoing radiance at a hit under the direct irradiance <paramref name="direct"/> (every light's, with its cosine,
    /// falloff and visibility) plus <paramref name="ambient"/>: albedo × (direct + ambient) + emission, with textures and
    /// the checker averaged over <paramref name="footprint"/> when it is valid.
    /// </summary>
    public static Double3 Shade(MaterialTable materials, int material, Double3 position, bool hasUv, (double U, double V) uv,
        Double3 direct, double ambient, in SurfaceFootprint footprint = default)
    {
        Double3 albedo = materials.BaseColor[material];
        Double3 emission = materials.Emission[material];
        TextureDesc? baseTexture = hasUv && materials.BaseColorTexture.Length > material ? materials.BaseColorTexture[material] : null;
        TextureDesc? emissiveTexture = hasUv && materials.EmissiveTexture.Length > material ? materials.EmissiveTexture[material] : null;
        if (baseTexture is not null) albedo = Double3.Mul(albedo, TextureSampling.Filtered(baseTexture, uv.U, uv.V, in footprint));
        if (emissiveTexture is not null) emission = Double3.Mul(emission, TextureSampling.Filtered(emissiveTexture, uv.U, uv.V, in footprint));
        if (baseTexture is null && materials.HasChecker[material] && footprint.IsValid)
        {
            double odd = FilteredChecker.OddWeight(position, in footprint, materials.CheckerScale[material]);
            albedo = Double3.Lerp(albedo, materials.CheckerColor[material], odd);
        }
        else if (baseTexture is null && materials.HasChecker[material])
        {
            double s = materials.CheckerScale[material];
            // Tiny offset keeps axis-aligned surfaces (a floor at y = 0) off the checker's cell boundary.
            long parity = (long)Math.Floor(position.X / s + 1e-7) + (long)Math.Floor(position.Y / s + 1e-7) + (long)Math.Floor(position.Z / s + 1e-7);
            if ((parity & 1) != 0) albedo = materials.CheckerColor[material];
        }
        Double3 lit = direct + new Double3(ambient, ambient, ambient);
        return Double3.Mul(albedo, lit) + emission;
    }

    /// <summary>
    /// Irradiance from point light <paramref name="light"/> on a surface at <paramref name="position"/> with unit facing
    /// <paramref name="normal"/>: Color·Intensity·cos θ·w(r) / r^Decay (0 when the light is behind the surface or beyond
    /// its range), unshadowed; see <see cref="PointLightDesc"/>.
    /// </summary>
    public static Double3 PointIrradiance(PointLightDesc light, Double3 position, Double3 normal)
    {
        Double3 toLight = light.Position - position;
        double r2 = toLight.LengthSquared();
        if (!(r2 > 0)) return default;
        double r = Math.Sqrt(r2);
        double cos = Double3.Dot(normal, toLight) / r;
        if (!(cos > 0)) return default;
        // The inverse-square default keeps its plain division (the bytes of scenes without range or decay do not move);
        // other decays (Godot's omni_attenuation) go through Pow.
        double e = light.Decay == 2 ? light.Intensity * cos / r2 : light.Intensity * cos * Math.Pow(r, -light.Decay);
        if (!double.IsPositiveInfinity(light.Range)) e *= RangeWindow(r, light.Range);
        return e > 0 ? light.Color * e : default;
    }

    /// <summary>
    /// (1 − (r/range)⁴)², clamped at 0: the smooth cut-off Godot 4 applies to omni lights, so a light fades to nothing at
    /// its range without a visible edge; 1 for an infinite range.
    /// </summary>
    public static double RangeWindow(double r, double range)
    {
        if (double.IsPositiveInfinity(range)) return 1;
        double q = r / range;
        q *= q;
        double w = Math.Max(1 - q * q, 0);
        return w * w;
    }

    /// <summary>Cosine of the light's incidence on a surface with unit facing <paramref name="normal"/> (0 when the light is behind it).</summary>
    public static double LightCosine(LightDesc light, Double3 normal) => Math.Max(0, -Double3.Dot(normal, light.Direction.Normalized()));

    /// <summary>A material's emission at a point (its emissive texture applied on meshes with UVs, over the footprint when given).</summary>
    public static Double3 Emission(MaterialTable materials, int material, bool hasUv, (double U, double V) uv, in SurfaceFootprint footprint = default)
    {
        Double3 emission = materials.Emission[material];
        TextureDesc? texture = hasUv && materials.EmissiveTexture.Length > material ? materials.EmissiveTexture[material] : null;
        return texture is null ? emission : Double3.Mul(emission, TextureSampling.Filtered(texture, uv.U, uv.V, in footprint));
    }
}
