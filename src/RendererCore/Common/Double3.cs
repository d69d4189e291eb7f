using System;
using System.Runtime.CompilerServices;

namespace XPrimeRay.RendererCore.Common;

/// <summary>
/// A double-precision 3-vector. Ray state is carried in double so that flat-space rays stay straight
/// to ~1e-12 relative and conserved quantities hold to ~1e-9 over thousands of steps.
/// </summary>
public readonly struct Double3 : IEquatable<Double3>
{
    public readonly double X, Y, Z;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Double3(double x, double y, double z) { X = x; Y = y; Z = z; }

    public static Double3 Zero => default;
    public static Double3 One => new(1, 1, 1);
    public static Double3 UnitX => new(1, 0, 0);
    public static Double3 UnitY => new(0, 1, 0);
    public static Double3 UnitZ => new(0, 0, 1);

    /// <summary>Component by index 0..2 (X, Y, Z).</summary>
    public double this[int axis] => axis == 0 ? X : axis == 1 ? Y : Z;

    public static Double3 operator +(Double3 a, Double3 b) => new(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
    public static Double3 operator -(Double3 a, Double3 b) => new(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
    public static Double3 operator -(Double3 a) => new(-a.X, -a.Y, -a.Z);
    public static Double3 operator *(Double3 a, double s) => new(a.X * s, a.Y * s, a.Z * s);
    public static Double3 operator *(double s, Double3 a) => new(a.X * s, a.Y * s, a.Z * s);
    public static Double3 operator /(Double3 a, double s) { double inv = 1.0 / s; return new(a.X * inv, a.Y * inv, a.Z * inv); }
    public static bool operator ==(Double3 a, Double3 b) => a.X == b.X && a.Y == b.Y && a.Z == b.Z;
    public static bool operator !=(Double3 a, Double3 b) => !(a == b);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static double Dot(Double3 a, Double3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Double3 Cross(Double3 a, Double3 b) =>
        new(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);

    /// <summary>Component-wise product.</summary>
    public static Double3 Mul(Double3 a, Double3 b) => new(a.X * b.X, a.Y * b.Y, a.Z * b.Z);
    public static Double3 Min(Double3 a, Double3 b) => new(Math.Min(a.X, b.X), Math.Min(a.Y, b.Y), Math.Min(a.Z, b.Z));
    public static Double3 Max(Double3 a, Double3 b) => new(Math.Max(a.X, b.X), Math.Max(a.Y, b.Y), Math.Max(a.Z, b.Z));
    public static Double3 Abs(Double3 a) => new(Math.Abs(a.X), Math.Abs(a.Y), Math.Abs(a.Z));
    public static Double3 Lerp(Double3 a, Double3 b, double t) => a + (b - a) * t;

    public double LengthSquared() => X * X + Y * Y + Z * Z;
    public double Length() => Math.Sqrt(X * X + Y * Y + Z * Z);
    public double MaxComponent() => Math.Max(X, Math.Max(Y, Z));
    public double MaxAbsComponent() => Math.Max(Math.Abs(X), Math.Max(Math.Abs(Y), Math.Abs(Z)));

    /// <summary>Unit vector along this one; the zero vector stays zero rather than becoming NaN.</summary>
    public Double3 Normalized()
    {
        double len = Length();
        return len > 0 ? this * (1.0 / len) : default;
    }

    public static double Distance(Double3 a, Double3 b) => (a - b).Length();

    public bool IsFinite() => double.IsFinite(X) && double.IsFinite(Y) && double.IsFinite(Z);

    public bool Equals(Double3 other) => this == other;
    public override bool Equals(object? obj) => obj is Double3 d && d == this;
    public override int GetHashCode() => HashCode.Combine(X, Y, Z);
    public override string ToString() => FormattableString.Invariant($"({X:R}, {Y:R}, {Z:R})");
}
