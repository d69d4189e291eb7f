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
        Double3 x, y = n, z;
        if (c < -1 + 1e-12)
        {
            x = Double3.UnitX; z = -Double3.UnitZ;
        }
        else
        {
            // Rodrigues with axis v = +Y × n = (n.Z, 0, −n.X): R = I + [v]× + [v]×² / (1 + c).
            double k = 1 / (1 + c);
            x = new Double3(1 - n.X * n.X * k, -n.X, -n.X * n.Z * k);
            z = new Double3(-n.X * n.Z * k, -n.Z, 1 - n.Z * n.Z * k);
        }
        return Affine3.FromColumns(x * scale, y * scale, z * scale, origin);
    }
}
