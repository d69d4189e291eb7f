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
    /// <summary>
    /// Which universe the segment starts in: 0 is the scene's own, whose geometry the pipeline tests; 1 is the far
    /// side of a wormhole (its copy of ℝ³ shares the scene's coordinates but not its objects). Every flat-space and
    /// black-hole transport emits 0.
    /// </summary>
    public int Universe;
    /// <summary>
    /// What happened at <see cref="B"/>: an index jump's refraction or total internal reflection ends a segment there
    /// (the next segment starts just off the surface, on the side the ray leaves into). Fits in the struct's padding.
    /// </summary>
    public Optics.InterfaceEvent EndEvent;

    public RaySeg(Double3 a, Double3 b, double traveledB, double radiusBound, int universe = 0)
    {
        A = a; B = b; TraveledB = traveledB; RadiusBound = radiusBound; Universe = universe; EndEvent = Optics.InterfaceEvent.None;
    }

    /// <summary>
    /// True when the segment starts in the scene's own universe, the only one with geometry: Pass-2 tests these and
    /// passes over the others, keeping the path length in step.
    /// </summary>
    public readonly bool InSceneUniverse => Universe == 0;

    /// <summary>Chord length |B − A|.</summary>
    public readonly double ChordLength => (B - A).Length();
}
