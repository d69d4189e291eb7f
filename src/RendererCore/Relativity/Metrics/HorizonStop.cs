using System;
using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// Where geodesic transports stop a ray at a horizon: r ≤ min(r₊(1 + margin), r₊ + 0.9(r_ph − r₊)), with r₊ the outer
/// horizon and r_ph the prograde circular photon orbit, the innermost radius at which an ingoing photon can still turn back
/// out (no photon has a periapsis in (r₊, r_ph); HorizonStopTests checks it by brute force over the constants of motion).
/// </summary>
/// <remarks>
/// The relative margin keeps rays off the coordinate singularity (Boyer–Lindquist) or the pile-up of past-directed rays
/// (Kerr–Schild). On its own it cuts into the photon region once r₊·margin exceeds r_ph − r₊: at the default margin 0.01
/// that happens from a ≈ 0.998 M on (a = 0.999 M: the relative margin stops rays at 1.0552 M, outside the prograde photon
/// orbit at 1.0521 M, and so captures rays that would have turned back). Any stop inside r_ph is exact, since a ray below it
/// can only fall in; the cap keeps a tenth of the gap (7·10⁻⁴ M at a = 0.999, 2·10⁻⁴ M at 0.9999) between the stop and r_ph as
/// a guard against integration error (10⁻⁸–10⁻⁶ M at the usual tolerances), and stops captured rays before the slow,
/// winding approach to a near-extremal horizon (a cap at half the gap took 23 % more steps on gargantua-zamo.json). Below
/// a ≈ 0.998 M (and for Schwarzschild, gap M) the relative margin is the smaller one, so the stop radius and every result
/// are unchanged there.
/// </remarks>
public static class HorizonStop
{
    /// <summary>Fraction of the horizon–photon-orbit gap beyond which no ray is stopped.</summary>
    public const double GapFraction = 0.9;

    /// <summary>The stop radius for outer horizon <paramref name="horizon"/>, prograde photon orbit <paramref name="photonOrbit"/> and relative margin.</summary>
    public static double Radius(double horizon, double photonOrbit, double margin) =>
        Math.Min(horizon * (1 + margin), horizon + GapFraction * (photonOrbit - horizon));

    /// <summary>Kerr's prograde circular photon orbit (Bardeen, Press &amp; Teukolsky 1972): r = 2M(1 + cos(⅔ arccos(−|a|/M))).</summary>
    public static double KerrProgradePhotonOrbit(double mass, double spin) =>
        2 * mass * (1 + Math.Cos(2.0 / 3 * Math.Acos(-Math.Min(1, Math.Abs(spin) / mass))));
}
