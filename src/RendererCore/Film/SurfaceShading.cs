using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Lambert under one directional light plus ambient, plus emission. No shadow rays in Tier 0.</summary>
public static class SurfaceShading
{
    /// <summary>Outgoing radiance at a hit; <paramref name="normal"/> is the unit normal facing the incoming ray.</summary>
    public static Double3 Shade(MaterialTable materials, int material, LightDesc light, Double3 position, Double3 normal)
    {
        Double3 albedo = materials.BaseColor[material];
        if (materials.HasChecker[material])
        {
            double s = materials.CheckerScale[material];
            // Tiny offset keeps axis-aligned surfaces (a floor at y = 0) off the checker's cell boundary.
            long parity = (long)Math.Floor(position.X / s + 1e-7) + (long)Math.Floor(position.Y / s + 1e-7) + (long)Math.Floor(position.Z / s + 1e-7);
            if ((parity & 1) != 0) albedo = materials.CheckerColor[material];
        }
        double diffuse = Math.Max(0, -Double3.Dot(normal, light.Direction.Normalized()));
        Double3 lit = light.Color * (light.Intensity * diffuse) + new Double3(light.Ambient, light.Ambient, light.Ambient);
        return Double3.Mul(albedo, lit) + materials.Emission[material];
    }
}
