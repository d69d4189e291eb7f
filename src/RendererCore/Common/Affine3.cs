using System;

namespace XPrimeRay.RendererCore.Common;

/// <summary>
/// Affine map x ↦ M·x + T in double precision (row-major 3×3 M). Used for the per-entity
/// WorldFromLocal / LocalFromWorld pairs of charter §6.
/// </summary>
public readonly struct Affine3
{
    public readonly double M00, M01, M02, M10, M11, M12, M20, M21, M22;
    public readonly Double3 T;

    public Affine3(double m00, double m01, double m02, double m10, double m11, double m12,
                   double m20, double m21, double m22, Double3 t)
    {
        M00 = m00; M01 = m01; M02 = m02; M10 = m10; M11 = m11; M12 = m12; M20 = m20; M21 = m21; M22 = m22; T = t;
    }

    public static Affine3 Identity => new(1, 0, 0, 0, 1, 0, 0, 0, 1, default);

    public static Affine3 Translation(Double3 t) => new(1, 0, 0, 0, 1, 0, 0, 0, 1, t);

    /// <summary>Columns of M are the images of the local axes.</summary>
    public static Affine3 FromColumns(Double3 c0, Double3 c1, Double3 c2, Double3 t) =>
        new(c0.X, c1.X, c2.X, c0.Y, c1.Y, c2.Y, c0.Z, c1.Z, c2.Z, t);

    /// <summary>Translation · Rotation(Euler XYZ degrees, applied X then Y then Z) · Scale.</summary>
    public static Affine3 FromTrs(Double3 translation, Double3 rotationDegrees, Double3 scale)
    {
        double rx = rotationDegrees.X * Math.PI / 180, ry = rotationDegrees.Y * Math.PI / 180, rz = rotationDegrees.Z * Math.PI / 180;
        Affine3 r = RotationZ(rz).Compose(RotationY(ry)).Compose(RotationX(rx));
        return FromColumns(r.Column(0) * scale.X, r.Column(1) * scale.Y, r.Column(2) * scale.Z, translation);
    }

    public static Affine3 RotationX(double a) { double c = Math.Cos(a), s = Math.Sin(a); return new(1, 0, 0, 0, c, -s, 0, s, c, default); }
    public static Affine3 RotationY(double a) { double c = Math.Cos(a), s = Math.Sin(a); return new(c, 0, s, 0, 1, 0, -s, 0, c, default); }
    public static Affine3 RotationZ(double a) { double c = Math.Cos(a), s = Math.Sin(a); return new(c, -s, 0, s, c, 0, 0, 0, 1, default); }

    public Double3 Column(int i) => i == 0 ? new(M00, M10, M20) : i == 1 ? new(M01, M11, M21) : new(M02, M12, M22);

    public Double3 TransformPoint(Double3 p) => TransformVector(p) + T;

    public Double3 TransformVector(Double3 v) => new(
        M00 * v.X + M01 * v.Y + M02 * v.Z,
        M10 * v.X + M11 * v.Y + M12 * v.Z,
        M20 * v.X + M21 * v.Y + M22 * v.Z);

    /// <summary>Applies Mᵀ: maps a gradient (covector) given in this map's output space back to its input space.</summary>
    public Double3 TransposeTransformVector(Double3 v) => new(
        M00 * v.X + M10 * v.Y + M20 * v.Z,
        M01 * v.X + M11 * v.Y + M21 * v.Z,
        M02 * v.X + M12 * v.Y + M22 * v.Z);

    /// <summary>this ∘ o: first apply <paramref name="o"/>, then this.</summary>
    public Affine3 Compose(in Affine3 o) => new(
        M00 * o.M00 + M01 * o.M10 + M02 * o.M20, M00 * o.M01 + M01 * o.M11 + M02 * o.M21, M00 * o.M02 + M01 * o.M12 + M02 * o.M22,
        M10 * o.M00 + M11 * o.M10 + M12 * o.M20, M10 * o.M01 + M11 * o.M11 + M12 * o.M21, M10 * o.M02 + M11 * o.M12 + M12 * o.M22,
        M20 * o.M00 + M21 * o.M10 + M22 * o.M20, M20 * o.M01 + M21 * o.M11 + M22 * o.M21, M20 * o.M02 + M21 * o.M12 + M22 * o.M22,
        TransformPoint(o.T));

    public double Determinant() =>
        M00 * (M11 * M22 - M12 * M21) - M01 * (M10 * M22 - M12 * M20) + M02 * (M10 * M21 - M11 * M20);

    /// <summary>Inverse map. Throws for a singular (e.g. zero-scale) transform.</summary>
    public Affine3 Inverse()
    {
        double det = Determinant();
        if (!(Math.Abs(det) > 1e-300) || !double.IsFinite(det))
            throw new InvalidOperationException("Transform is singular (a zero scale?) and cannot be inverted.");
        double inv = 1.0 / det;
        var r = new Affine3(
            (M11 * M22 - M12 * M21) * inv, (M02 * M21 - M01 * M22) * inv, (M01 * M12 - M02 * M11) * inv,
            (M12 * M20 - M10 * M22) * inv, (M00 * M22 - M02 * M20) * inv, (M02 * M10 - M00 * M12) * inv,
            (M10 * M21 - M11 * M20) * inv, (M01 * M20 - M00 * M21) * inv, (M00 * M11 - M01 * M10) * inv, default);
        Double3 t = -r.TransformVector(T);
        return new Affine3(r.M00, r.M01, r.M02, r.M10, r.M11, r.M12, r.M20, r.M21, r.M22, t);
    }

    /// <summary>Largest factor by which this map can stretch a vector (Frobenius bound on the spectral norm).</summary>
    public double MaxStretchBound() => Math.Sqrt(
        M00 * M00 + M01 * M01 + M02 * M02 + M10 * M10 + M11 * M11 + M12 * M12 + M20 * M20 + M21 * M21 + M22 * M22);

    /// <summary>Image of a box: the box around its eight transformed corners.</summary>
    public Aabb3 TransformBox(in Aabb3 b)
    {
        if (b.IsEmpty) return b;
        Aabb3 r = Aabb3.Empty;
        for (int i = 0; i < 8; i++)
        {
            var c = new Double3((i & 1) != 0 ? b.Max.X : b.Min.X, (i & 2) != 0 ? b.Max.Y : b.Min.Y, (i & 4) != 0 ? b.Max.Z : b.Min.Z);
            r = r.Include(TransformPoint(c));
        }
        return r;
    }
}
