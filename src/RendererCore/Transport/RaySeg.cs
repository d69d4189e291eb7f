using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// One bounded piece of a curved ray: the universal output of every transport tier (charter §8.1).
/// The true path between <see cref="A"/> and <see cref="B"/> stays inside the capsule of radius
/// <see cref="RadiusBound"/> around the chord A→B.
/// </summary>
[StructLayout(LayoutKind.Sequential)]
public struct RaySeg
{
    /// <summary>Segment start, world space.</summary>
    public Double3 A;
    /// <summary>Segment end, world space.</summary>
    public Double3 B;
    /// <summary>Cumulative path length (arc length in the scene's Euclidean metric) at B.</summary>
    public double TraveledB;
    /// <summary>Conservative envelope radius around the chord.</summary>
    public double RadiusBound;

    public RaySeg(Double3 a, Double3 b, double traveledB, double radiusBound)
    {
        A = a; B = b; TraveledB = traveledB; RadiusBound = radiusBound;
    }

    /// <summary>Chord length |B − A|.</summary>
    public readonly double ChordLength => (B - A).Length();
}
