using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Common;

/// <summary>
/// Scalar forms of library math that GPU kernel compilers (ILGPU) cannot translate: <see cref="Math.SinCos"/> goes
/// through a JIT-only constant test, and <see cref="Math.Clamp(double, double, double)"/> and <see cref="Math.Sign(double)"/> can throw, so the physics calls
/// these instead and runs the same code on CPU and GPU.
/// </summary>
public static class ScalarMath
{
    /// <summary>sin x and cos x, each from its own library call (on .NET both match <see cref="Math.SinCos"/> bit for bit).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void SinCos(double x, out double sin, out double cos)
    {
        sin = Math.Sin(x);
        cos = Math.Cos(x);
    }

    /// <summary>
    /// <paramref name="value"/> limited to [min, max] with <see cref="Math.Clamp(double, double, double)"/>'s exact results
    /// (NaN stays NaN, −0 stays −0), for callers whose bounds are ordered by construction (no argument check, which a kernel cannot throw).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static double Clamp(double value, double min, double max) => value < min ? min : value > max ? max : value;

    /// <summary>As <see cref="Clamp(double, double, double)"/> for integers (<see cref="Math.Clamp(int, int, int)"/>'s results for ordered bounds).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static int Clamp(int value, int min, int max) => value < min ? min : value > max ? max : value;

    /// <summary>
    /// The sign of <paramref name="value"/> as −1, 0 or +1, as <see cref="Math.Sign(double)"/> gives it, except that NaN gives 0
    /// where Math.Sign throws (kernels cannot throw; a NaN state ends its ray as a numerical failure anyway).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static int Sign(double value) => value > 0 ? 1 : value < 0 ? -1 : 0;
}
