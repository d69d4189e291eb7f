using System;
using System.Collections.Generic;
using System.Diagnostics;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// Throat compositing (charter §15.4) as a preview: every mouth a camera ray can leave by after its first throat is
/// rendered once, per ray and in full, into an all-sky (equirectangular) film seen from the mouth's centre in its own
/// universe; a composited ray (<see cref="TerminationCode.Composited"/>) then takes its colour from that film in the
/// direction it leaves the mouth, bilinearly between film pixels, instead of being followed on. What it loses: the far
/// side's parallax across the mouth (the ray leaves from a point of the mouth's sphere, the film from its centre), the
/// film's resolution, and any second throat crossing on the same ray (the film's own rays still cross further throats).
/// </summary>
public sealed class ThroatComposite
{
    private readonly MouthFilm[] _films;

    private ThroatComposite(MouthFilm[] films, long rays, double milliseconds) { _films = films; Rays = rays; Milliseconds = milliseconds; }

    /// <summary>Number of mouth films rendered.</summary>
    public int FilmCount => _films.Length;
    /// <summary>Camera rays of all mouth films together.</summary>
    public long Rays { get; }
    /// <summary>Wall time the films took.</summary>
    public double Milliseconds { get; }

    private sealed record MouthFilm(int Universe, MouthPlacement Mouth, double Radius, int Width, int Height, float[] Radiance);

    /// <summary>
    /// Renders the films of <paramref name="snapshot"/>'s atlas: one per mouth whose partner lies in the camera's universe,
    /// at the atlas's film size, on <paramref name="threads"/> threads (the films do not depend on the count).
    /// </summary>
    /// <exception cref="ArgumentException">The snapshot has no atlas.</exception>
    /// <exception cref="XPrimeRay.RendererCore.Relativity.Metrics.MetricSetupException">The atlas's wormholes are malformed (as for the per-ray transport).</exception>
    public static ThroatComposite Render(SceneSnapshot snapshot, int threads, int maxSegmentsPerRay)
    {
        AtlasDesc atlas = snapshot.Atlas?.Desc ?? throw new ArgumentException("throat compositing needs a scene with an atlas", nameof(snapshot));
        long start = Stopwatch.GetTimestamp();
        WormholeSceneGraph<CompactFlareProfile> graph = AtlasTransportSelector.Graph(atlas);
        var geometry = new AtlasGeometryQueryProvider(snapshot);
        var films = new List<MouthFilm>();
        long rays = 0;
        for (int w = 0; w < graph.Wormholes.Length; w++)
            for (int side = 1; side >= -1; side -= 2)
            {
                // Before its first throat a camera ray is in the camera's universe, so it can only leave by the partner of a mouth there.
                if (graph.Wormhole(w).Mouth(-side).Universe != atlas.CameraUniverse) continue;
                MouthPlacement mouth = graph.Wormhole(w).Mouth(side);
                var camera = new CameraDesc
                {
                    Model = CameraModelKind.Equirectangular, WorldFromCamera = mouth.WorldFromMouth,
                    Width = atlas.FilmWidth, Height = atlas.FilmHeight, SamplesPerPixel = 1,
                };
                SceneSnapshot view = snapshot.WithCamera(camera);
                var film = new FilmBuffer(camera.Width, camera.Height);
                var bands = new BandRenderer<MouthFilmTransport<CompactFlareProfile, DormandPrince5<RayState4>>, AtlasSegmentStart, AtlasGeometryQueryProvider>(
                    view, AtlasTransportSelector.ForMouthFilm(atlas, graph, w, side, snapshot.Atlas.OccupiedMouths), geometry, film, maxSegmentsPerRay);
                var stats = new RenderStats();
                FrameRenderer.Render(bands, view, new RenderOptions { Threads = threads, MaxSegmentsPerRay = maxSegmentsPerRay }, stats);
                rays += (long)camera.Width * camera.Height;
                films.Add(new MouthFilm(mouth.Universe, mouth, graph.Wormhole(w).WorldRadius(side), camera.Width, camera.Height, film.Radiance));
            }
        return new ThroatComposite([.. films], rays, Stopwatch.GetElapsedTime(start).TotalMilliseconds);
    }

    /// <summary>
    /// The colour a ray sees that left a mouth of <paramref name="universe"/> at <paramref name="position"/> (on its sphere)
    /// along unit <paramref name="direction"/>: the film of the mouth whose sphere is nearest, bilinearly interpolated
    /// (wrapping in longitude, clamped at the poles). Black where no film covers the universe.
    /// </summary>
    public Double3 Radiance(int universe, Double3 position, Double3 direction)
    {
        MouthFilm? film = null;
        double best = double.PositiveInfinity;
        foreach (MouthFilm f in _films)
        {
            if (f.Universe != universe) continue;
            double gap = Math.Abs(Double3.Distance(position, f.Mouth.Centre) - f.Radius);
            if (gap < best) { best = gap; film = f; }
        }
        if (film is null) return default;
        // The film's camera frame is the mouth's: right +X, up +Y, forward −Z (CameraFrame), longitude from forward towards right.
        Double3 local = film.Mouth.DirectionToLocal(direction);
        double longitude = Math.Atan2(local.X, -local.Z), latitude = Math.Asin(Math.Clamp(local.Y, -1, 1));
        double x = film.Width * (longitude / (2 * Math.PI) + 0.5) - 0.5, y = Math.Clamp(film.Height * (0.5 - latitude / Math.PI) - 0.5, 0, film.Height - 1);
        int x0 = (int)Math.Floor(x), y0 = Math.Min((int)y, film.Height - 2 < 0 ? 0 : film.Height - 2);
        double fx = x - x0, fy = film.Height > 1 ? y - y0 : 0;
        int xa = ((x0 % film.Width) + film.Width) % film.Width, xb = (xa + 1) % film.Width, y1 = Math.Min(y0 + 1, film.Height - 1);
        return Lerp(Lerp(Pixel(film, xa, y0), Pixel(film, xb, y0), fx), Lerp(Pixel(film, xa, y1), Pixel(film, xb, y1), fx), fy);
    }

    private static Double3 Pixel(MouthFilm f, int x, int y)
    {
        int o = 3 * (y * f.Width + x);
        return new Double3(f.Radiance[o], f.Radiance[o + 1], f.Radiance[o + 2]);
    }

    private static Double3 Lerp(Double3 a, Double3 b, double t) => a + (b - a) * t;
}
