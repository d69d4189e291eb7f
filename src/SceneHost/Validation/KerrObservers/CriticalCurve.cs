using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Validation.KerrObservers;

/// <summary>
/// The predicted shadow edge on a camera's film: the spherical photon orbits the camera's polar angle sees
/// (<see cref="SphericalPhotonOrbits.SeenFrom"/>), each with both signs of p_θ, as photons arriving outward (p_r &gt; 0) in the FIDO
/// frame (<see cref="FidoFrame.PhotonDirection"/>), seen by the expected camera (<see cref="ExpectedCamera.LookDirection"/>) and
/// projected onto the film (<see cref="FilmMap.Pixel"/>). A closed polyline in film pixels.
/// </summary>
public sealed class CriticalCurve
{
    /// <summary>The closed polyline (first point repeated at the end).</summary>
    public IReadOnlyList<(double X, double Y)> Points { get; }
    /// <summary>The mean of the polyline's vertices: a point inside the (convex) shadow.</summary>
    public (double X, double Y) Centre { get; }

    /// <param name="camera">The observer and its camera, whose sky angles the curve is drawn in.</param>
    /// <param name="film">The map from those angles to film pixels.</param>
    /// <param name="samples">Points per half (orbit radii r = r_a + (r_b − r_a)(1 − cos s)/2 for s uniform in [0, π], which spaces
    /// them evenly along the curve near its ends, where Θ = 0 and the curve's r-parametrisation has a square-root speed).</param>
    public CriticalCurve(ExpectedCamera camera, FilmMap film, int samples = 2000)
    {
        double m = camera.Fido.Mass, a = camera.Fido.Spin;
        (double lo, double hi) = SphericalPhotonOrbits.SeenFrom(m, a, camera.Fido.Theta);
        var north = new List<(double, double)>(); // p_θ < 0: the photon moves north, so it is seen below the centre
        var south = new List<(double, double)>();
        for (int i = 0; i <= samples; i++)
        {
            double r = lo + (hi - lo) * (1 - Math.Cos(Math.PI * i / samples)) / 2;
            double b = SphericalPhotonOrbits.B(m, a, r), q2 = SphericalPhotonOrbits.Q2(m, a, r);
            north.Add(film.Pixel(camera.LookDirection(camera.Fido.PhotonDirection(b, q2, 1, -1, out _))));
            south.Add(film.Pixel(camera.LookDirection(camera.Fido.PhotonDirection(b, q2, 1, 1, out _))));
        }
        south.Reverse();
        var all = new List<(double X, double Y)>(north);
        all.AddRange(south);
        all.Add(north[0]); // Θ vanishes at the ends only to rounding: the halves meet there within ~10⁻⁵ px, joined explicitly
        Points = all;
        double sx = 0, sy = 0;
        foreach (var (x, y) in all) { sx += x; sy += y; }
        Centre = (sx / all.Count, sy / all.Count);
    }

    /// <summary>Distance (pixels) from a film point to the polyline.</summary>
    public double DistanceTo(double x, double y)
    {
        double best = double.PositiveInfinity;
        for (int i = 0; i + 1 < Points.Count; i++)
        {
            (double ax, double ay) = Points[i];
            (double bx, double by) = Points[i + 1];
            double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
            double t = len2 > 0 ? Math.Clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0, 1) : 0;
            double ex = ax + t * dx - x, ey = ay + t * dy - y;
            best = Math.Min(best, Math.Sqrt(ex * ex + ey * ey));
        }
        return best;
    }

    /// <summary>Distance from the centre to the polyline along the unit film direction (cos ψ, sin ψ) (the last crossing).</summary>
    public double RadiusAlong(double cos, double sin)
    {
        (double cx, double cy) = Centre;
        double best = double.NaN;
        for (int i = 0; i + 1 < Points.Count; i++)
        {
            (double ax, double ay) = Points[i];
            (double bx, double by) = Points[i + 1];
            // c + t(cos, sin) = a + s(b − a), solved for t ≥ 0, s ∈ [0, 1].
            double ex = bx - ax, ey = by - ay, det = ex * sin - ey * cos;
            if (det == 0) continue;
            double wx = ax - cx, wy = ay - cy;
            double t = (ex * wy - ey * wx) / det, s = (cos * wy - sin * wx) / det;
            // A line through a vertex meets both of its segments at s = 1 and s = 0, up to rounding either way.
            if (s >= -1e-9 && s <= 1 + 1e-9 && t >= 0 && !(t <= best)) best = t;
        }
        return best;
    }
}
