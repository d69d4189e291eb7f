using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Orientation of planes and disks, which are authored by their normal.</summary>
internal static class NormalFrame
{
    /// <summary>
    /// The shortest-arc rotation taking +Y to the unit <paramref name="normal"/> (for −Y: 180° about +X),
    /// with the columns scaled by <paramref name="scale"/> and translated to <paramref name="origin"/>.
    /// Planes and disks are symmetric about their normal, so the tangent choice only has to be consistent.
    /// </summary>
    public static Affine3 FromNormal(Double3 origin, Double3 normal, double scale)
    {
        Double3 n = normal.Normalized();
        double c = n.Y; // cos of the angle between +Y and n
        double s2 = n.X * n.X + n.Z * n.Z; // sin² of that angle, accurate even when n is near −Y
        Double3 x, y = n, z;
        if (c < 0 && s2 < 1e-300)
        {
            x = Double3.UnitX; z = -Double3.UnitZ;
        }
        else
        {
            // Rodrigues with axis v = +Y × n = (n.Z, 0, −n.X): R = I + [v]× + [v]×² / (1 + c).
            // Near −Y, 1 + c cancels; (1 − c)/sin² is the same number without the cancellation.
            double k = c >= 0 ? 1 / (1 + c) : (1 - c) / s2;
            x = new Double3(1 - n.X * n.X * k, -n.X, -n.X * n.Z * k);
            z = new Double3(-n.X * n.Z * k, -n.Z, 1 - n.Z * n.Z * k);
        }
        return Affine3.FromColumns(x * scale, y * scale, z * scale, origin);
    }
}
