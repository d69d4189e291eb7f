using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// A film sample's ray bundle (as DNGR traces one): besides the sample's own ray, one neighbour offset by
/// <see cref="Offset"/> pixels along film x and one along film y, through the same lens point and the same transport,
/// so the bundle works for every tier (GRIN, Gordon media, Kerr, wormholes) without a variational equation. Forward
/// differences of the neighbours' ends give the footprint's axes per pixel; where a neighbour ends elsewhere (a horizon,
/// another universe, no plane crossing) the neighbour on the other side is tried. The sky solid angle per square
/// pixel is the end differences' cross product and the magnification the launch differences' over it. A forward
/// difference is the map's derivative half an offset away, but a star splatted with it (<see cref="PointStars"/>) uses
/// the same Jacobian for its kernel's shape and for its normalisation, and the two O(h) errors cancel in the star's total
/// (the kernel stretched by 1 + ε, its sum over pixels grows by 1 + ε, the weight shrinks by 1/(1 + ε)).
/// </summary>
public static class RayBundle
{
    /// <summary>
    /// Neighbour offset in pixels: small enough that the bundle's forward differences err by O(h·∂J/J) ≲ 1 % where the
    /// map bends on the scale of a pixel, large enough that the integrators' local error (≤ 1e-6 of the step) is far
    /// below the neighbours' separation (h times a pixel's angle, ~1e-4 rad at 1080p).
    /// </summary>
    public const double Offset = 0.25;

    /// <summary>
    /// The sky bundle's neighbour offset for a sample standing for a box of side <paramref name="scale"/> pixels: one
    /// pixel at one sample per pixel (scale 1), where the neighbours are the adjacent pixels' own camera rays (the x
    /// neighbour on the left and the y neighbour below, tried first, are rays the render traces anyway:
    /// <see cref="SkyNeighbour"/>), so its differences are the secants between pixel centres, the grid the stars' tents
    /// and the sky box are laid on; <see cref="Offset"/> above. Surfaces keep <see cref="Offset"/>: a floor's perspective
    /// bends the map within a pixel along y, where a one-pixel secant filters visibly worse (docs/PERFORMANCE.md).
    /// </summary>
    public static double SkyOffsetFor(double scale) => scale >= 1 ? 1 : Offset;

    /// <summary>
    /// The sky footprint of the sample at film point (<paramref name="filmX"/>, <paramref name="filmY"/>) and lens point
    /// (<paramref name="lensU"/>, <paramref name="lensV"/>), whose ray escaped along unit <paramref name="end"/> into
    /// universe <paramref name="universe"/>; <paramref name="scale"/> is the box side the sample stands for. False
    /// (and no footprint) when neither neighbour of an axis escapes into the same universe. The x axis tries −h first,
    /// the y axis +h; at one sample per pixel those are pixel (<paramref name="column"/> − 1, <paramref name="row"/>) and
    /// (<paramref name="column"/>, <paramref name="row"/> + 1), whose escaped rays <paramref name="left"/> and
    /// <paramref name="below"/> stand in for tracing them when they are those pixels' (a default value never does).
    /// </summary>
    public static bool TrySky<TTransport, TCamera>(in TTransport transport, in TCamera camera, double filmX, double filmY, double lensU, double lensV,
        Double3 end, int universe, double scale, out SkyFootprint footprint,
        in SkyNeighbour left = default, in SkyNeighbour below = default, int row = -1, int column = -1)
        where TTransport : struct, IRayTransport where TCamera : struct, ICameraModelProvider
    {
        footprint = default;
        if (!camera.TryGenerateRay(filmX, filmY, lensU, lensV, out RayState3 centre)) return false;
        double h = SkyOffsetFor(scale);
        if (!SkyAxis(transport, camera, filmX, filmY, 1, 0, h, lensU, lensV, centre.Direction, end, universe, in left, row, column - 1, out Double3 lx, out Double3 dx)
            || !SkyAxis(transport, camera, filmX, filmY, 0, 1, h, lensU, lensV, centre.Direction, end, universe, in below, row + 1, column, out Double3 ly, out Double3 dy))
            return false;
        double launch = Double3.Cross(lx, ly).Length(), sky = Double3.Cross(dx, dy).Length();
        if (!(launch > 0) || !(sky > 0)) return false;
        footprint = new SkyFootprint(dx, dy, sky, launch / sky, scale);
        return true;
    }

    /// <summary>The side a sky axis tries first: −h along x (the row's previous pixel), +h along y (the pixel below).</summary>
    public static int FirstSkySide(int ax) => ax != 0 ? -1 : 1;

    /// <summary>
    /// The footprint on the surface hit at <paramref name="hit"/> (geometric normal <paramref name="normal"/>) by the
    /// sample at the given film and lens point: each neighbour is followed until its path crosses the hit's tangent plane.
    /// False (no footprint) when neither neighbour of an axis crosses it.
    /// </summary>
    public static bool TrySurface<TTransport, TCamera>(in TTransport transport, in TCamera camera, double filmX, double filmY, double lensU, double lensV,
        Double3 hit, Double3 normal, double scale, out SurfaceFootprint footprint, int universe = 0)
        where TTransport : struct, IRayTransport where TCamera : struct, ICameraModelProvider
    {
        footprint = default;
        if (!SurfaceAxis(transport, camera, filmX, filmY, 1, 0, lensU, lensV, hit, normal, universe, out Double3 dx)
            || !SurfaceAxis(transport, camera, filmX, filmY, 0, 1, lensU, lensV, hit, normal, universe, out Double3 dy))
            return false;
        footprint = new SurfaceFootprint(dx, dy, scale);
        return true;
    }

    /// <remarks>
    /// <paramref name="traced"/> stands in for the first side's neighbour where it is pixel (<paramref name="tracedColumn"/>,
    /// <paramref name="tracedRow"/>)'s escaped ray and that pixel is the neighbour's start (offset one pixel).
    /// </remarks>
    private static bool SkyAxis<TTransport, TCamera>(in TTransport transport, in TCamera camera, double x, double y, int ax, int ay, double offset,
        double lu, double lv, Double3 launch, Double3 end, int universe, in SkyNeighbour traced, int tracedRow, int tracedColumn,
        out Double3 launchRate, out Double3 endRate)
        where TTransport : struct, IRayTransport where TCamera : struct, ICameraModelProvider
    {
        launch = launch.Normalized();
        for (int k = 0, side = FirstSkySide(ax); k < 2; k++, side = -side)
        {
            double h = side * offset;
            if (!camera.TryGenerateRay(x + h * ax, y + h * ay, lu, lv, out RayState3 ray)) continue;
            if (k == 0 && offset == 1 && traced.IsPixel(tracedRow, tracedColumn, out Double3 neighbourEnd, out int neighbourUniverse)) { }
            else
            {
                var sink = new Discard();
                TransportResult r = transport.Advance(ray, ref sink);
                if (r.Termination != TerminationCode.Escaped) continue;
                neighbourEnd = r.Final.Direction.Normalized(); neighbourUniverse = r.Universe;
            }
            if (neighbourUniverse != universe) continue;
            launchRate = (ray.Direction.Normalized() - launch) / h;
            endRate = (neighbourEnd - end) / h;
            return true;
        }
        launchRate = endRate = default;
        return false;
    }

    private static bool SurfaceAxis<TTransport, TCamera>(in TTransport transport, in TCamera camera, double x, double y, int ax, int ay, double lu, double lv,
        Double3 hit, Double3 normal, int universe, out Double3 rate)
        where TTransport : struct, IRayTransport where TCamera : struct, ICameraModelProvider
    {
        for (int side = 1; side >= -1; side -= 2)
        {
            double h = side * Offset;
            if (!camera.TryGenerateRay(x + h * ax, y + h * ay, lu, lv, out RayState3 ray)) continue;
            if (!TryPlaneCrossing(transport, ray, hit, normal, out Double3 crossing, universe)) continue;
            rate = (crossing - hit) / h;
            return true;
        }
        rate = default;
        return false;
    }

    /// <summary>
    /// Where <paramref name="ray"/>'s chain through <paramref name="transport"/> first crosses the plane through
    /// <paramref name="point"/> with normal <paramref name="normal"/> in universe <paramref name="universe"/> (an atlas
    /// scene's segments in other universes lie in other spaces, so they never count).
    /// </summary>
    public static bool TryPlaneCrossing<TTransport>(in TTransport transport, RayState3 ray, Double3 point, Double3 normal, out Double3 crossing, int universe = 0)
        where TTransport : struct, IRayTransport
    {
        var sink = new PlaneCrossing(point, normal, universe);
        transport.Advance(ray, ref sink);
        crossing = sink.Crossing;
        return sink.Found;
    }

    /// <summary>Takes every segment and keeps none: only the ray's end matters.</summary>
    private struct Discard : ISegmentSink
    {
        public bool Accept(in RaySeg segment) => true;
    }

    /// <summary>Stops the ray where its chain first crosses the plane through <c>point</c> with normal <c>normal</c>.</summary>
    private struct PlaneCrossing(Double3 point, Double3 normal, int universe) : ISegmentSink
    {
        public bool Found;
        public Double3 Crossing;

        public bool Accept(in RaySeg segment)
        {
            if (segment.Universe != universe) return true;
            double a = Double3.Dot(segment.A - point, normal), b = Double3.Dot(segment.B - point, normal);
            if (a * b > 0 || (a == 0 && b == 0)) return true;
            double t = a / (a - b);
            Crossing = segment.A + (segment.B - segment.A) * t;
            Found = true;
            return false;
        }
    }
}
