using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Optics;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Which normal a dielectric surface refracts and reflects in (shared by the renderer and <c>trace</c>).</summary>
public static class DielectricSurface
{
    /// <summary>
    /// The index just inside a dielectric at hit <paramref name="position"/>: the material's ior, or for glass filled by a
    /// field that field's n read <see cref="SpawnedRays.Offset"/> (relative to 1 + |x|∞) along <paramref name="inward"/>,
    /// where the spawned ray inside starts, so the jump is the one that ray sees.
    /// </summary>
    public static double InteriorIndex(Snapshot.SceneSnapshot snapshot, int material, Double3 position, Double3 inward)
    {
        if (snapshot.InteriorOf(material) is not { } medium) return snapshot.Materials.Ior[material];
        double offset = SpawnedRays.Offset * (1 + position.MaxAbsComponent());
        return medium.FieldSystem.IndexAt(position + inward.Normalized() * offset, out _);
    }

    /// <summary>
    /// The tangent of a curved path in <paramref name="field"/> where it meets a surface at <paramref name="hit"/>, from
    /// the transport's state at the start of the chord the hit was found on (<paramref name="start"/>, its tangent exact):
    /// the tangent turns by the ray equation's acceleration a along the way, so over the chord's part of length s,
    /// t(hit) ≈ t₀ + (a(x₀) + a(hit))·s/2 (trapezoid rule, error O(s³·|a''|)). Refraction out of a field-filled glass needs
    /// the tangent, not the chord, which is off by ~|a|·L/2 (1e-3 rad for a Luneburg ball's τ-bounded pieces).
    /// </summary>
    public static Double3 ArrivingTangent(in Fields.FieldSystem field, in Transport.RayState3 start, Double3 hit)
    {
        Double3 t0 = start.Direction.Normalized();
        double s = (hit - start.Position).Length();
        Double3 a0 = field.AccelAt(start.Position, t0);
        // Predictor, then the trapezoid corrector with the acceleration at the hit along the predicted tangent.
        Double3 predicted = (t0 + a0 * s).Normalized();
        Double3 t = t0 + (a0 + field.AccelAt(hit, predicted)) * (0.5 * s);
        return t.IsFinite() && t.Length() > 0 ? t.Normalized() : t0;
    }

    /// <summary>
    /// The shading normal (a mesh's interpolated normal, so a smooth mesh refracts like the surface it approximates
    /// rather than like its facets) turned to face the arriving ray <paramref name="d"/>, unless with it the refracted ray
    /// would go back out, or the reflected ray in, through the geometric surface (<paramref name="geometric"/>, facing
    /// the ray): then the geometric normal.
    /// </summary>
    public static Double3 Normal(Double3 d, Double3 shading, Double3 geometric, double n1, double n2)
    {
        Double3 m = Double3.Dot(shading, geometric) > 0 ? shading : geometric;
        if (m == geometric) return m;
        if (Double3.Dot(d, m) >= 0 || Double3.Dot(Interface.Reflect(d, m), geometric) <= 0) return geometric;
        if (Interface.Refract(d, m, n1, n2, out Double3 t) && Double3.Dot(t, geometric) >= 0) return geometric;
        return m;
    }
}
