using System;
using System.Runtime.Intrinsics;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// The process-wide switch of the lane-parallel transports (several rays per SIMD register: Kerr–Schild and GRIN rows),
/// environment variable <c>XPRIMERAY_RAY_LANES</c>: <c>on</c> (or unset) lets <see cref="BandRenderer{TTransport, TStart, TGeometry}"/>
/// use them where they apply, <c>off</c> keeps every row on the one-ray-at-a-time path. The images are the same either
/// way, byte for byte; the switch is for timing one against the other.
/// </summary>
public static class RayLaneSwitch
{
    /// <summary>Rays per register on this CPU: 8 (AVX-512), 4 (AVX2) or 1 (no vector unit: lane rows do not run).</summary>
    public static int Width => Vector512.IsHardwareAccelerated ? 8 : Vector256.IsHardwareAccelerated ? 4 : 1;

    /// <summary>The environment variable's name.</summary>
    public const string Variable = "XPRIMERAY_RAY_LANES";

    /// <summary>Whether lane-parallel rows may run.</summary>
    /// <exception cref="RayLaneSwitchException">The variable holds something other than on or off.</exception>
    public static bool Enabled => Read(Environment.GetEnvironmentVariable(Variable));

    /// <summary><see cref="Enabled"/> for a value of the variable (null: unset).</summary>
    /// <exception cref="RayLaneSwitchException"><paramref name="value"/> is neither on nor off.</exception>
    public static bool Read(string? value) => value switch
    {
        null or "" or "on" => true,
        "off" => false,
        _ => throw new RayLaneSwitchException($"{Variable}='{value}' is not a setting: use {Variable}=on (the default: rows trace several rays per register where they can) "
            + $"or {Variable}=off (one ray at a time), or unset it"),
    };
}

/// <summary>A value of <see cref="RayLaneSwitch.Variable"/> that is not a setting; the message says which values are.</summary>
public sealed class RayLaneSwitchException(string message) : ArgumentException(message);
