using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Tensors;

/// <summary>
/// Four doubles indexed 0..3 (t, then the chart's three spatial coordinates): a point x^μ, a vector k^μ
/// or a covector p_μ. A fixed buffer, so loops over μ index it directly with no copies or dispatch; not an inline
/// array, whose length GPU kernel compilers (ILGPU) cannot see (a fixed buffer's size is in the metadata).
/// </summary>
public unsafe struct Vector4d
{
    private fixed double _e[4];

    /// <summary>Component μ (0 = t).</summary>
    public double this[int mu]
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)] readonly get => _e[mu];
        [MethodImpl(MethodImplOptions.AggressiveInlining)] set => _e[mu] = value;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Vector4d(double t, double x, double y, double z)
    {
        this[0] = t; this[1] = x; this[2] = y; this[3] = z;
    }

    /// <summary>Component 0 (coordinate time).</summary>
    public double T { readonly get => this[0]; set => this[0] = value; }
    /// <summary>Component 1 (x, or r, or ℓ).</summary>
    public double X { readonly get => this[1]; set => this[1] = value; }
    /// <summary>Component 2 (y, or θ).</summary>
    public double Y { readonly get => this[2]; set => this[2] = value; }
    /// <summary>Component 3 (z, or φ).</summary>
    public double Z { readonly get => this[3]; set => this[3] = value; }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector4d operator +(in Vector4d a, in Vector4d b) => new(a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]);
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector4d operator -(in Vector4d a, in Vector4d b) => new(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]);
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector4d operator *(in Vector4d a, double s) => new(a[0] * s, a[1] * s, a[2] * s, a[3] * s);

    /// <summary>a + s·b.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Vector4d AddScaled(in Vector4d a, in Vector4d b, double s) =>
        new(a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]);

    /// <summary>Plain component sum Σ a_μ b^μ (a covector applied to a vector).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static double Contract(in Vector4d a, in Vector4d b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];

    public readonly bool IsFinite() =>
        double.IsFinite(this[0]) && double.IsFinite(this[1]) && double.IsFinite(this[2]) && double.IsFinite(this[3]);

    public override readonly string ToString() => $"({this[0]:G6}, {this[1]:G6}, {this[2]:G6}, {this[3]:G6})";
}
