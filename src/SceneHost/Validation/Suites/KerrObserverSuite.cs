using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.Linq;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Validation.KerrObservers;

namespace XPrimeRay.SceneHost.Validation.Suites;

/// <summary>
/// Kerr validated the way a film camera sees it (James et al. 2015, Class. Quantum Grav. 32 065001): observers at finite
/// distance, riding with the FIDO or on a circular orbit, near holes up to a = 0.999. Every measurement goes through the
/// renderer's own camera path (PinholeCamera → TetradLaunch → ObserverTetrad → GeodesicTransport, as TransportSelector builds it
/// for a scene) and is compared with closed forms: spherical photon orbits (Bardeen 1973, Teo 2003) seen through the FIDO-frame
/// direction formulas (<see cref="FidoFrame"/>) and special-relativistic aberration (<see cref="ExpectedCamera"/>).
/// </summary>
public sealed class KerrObserverSuite : IValidationSuite
{
    public string Name => "kerr-observers";
    public string Description => "Kerr shadows seen by FIDO and orbiting cameras at finite distance (spins to 0.999), the direction ↔ (b, q) map, the photon ring of a thin disk.";

    /// <summary>Film lines per shadow (evenly spaced in angle about the predicted centre).</summary>
    public const int EdgeLines = 16;

    /// <summary>Bisection resolution of the measured edge, pixels (its half-width, 4.9·10⁻⁴ px, is the floor of the measurement).</summary>
    public const double EdgeResolution = 1.0 / 1024;

    /// <summary>
    /// Tolerance of a shadow edge against the prediction, pixels of the setup's 1024² film (its field of view frames the shadow:
    /// a pixel is 3.8′–5.9′ at the centre). Budget, measured 2026-12-22: the bisection's half-width 4.9·10⁻⁴ px; the predicted
    /// polyline (2000 points per half, evenly spaced along the curve) ~10⁻⁴ px; the integrator (DOPRI5 at the scene default
    /// tolerance 10⁻⁸) up to 5.4·10⁻³ px, for the near-critical rays that wind at r ≈ 1.05 M around a = 0.999 in the Kerr–Schild
    /// chart (at tolerance 10⁻¹⁰ every case falls to the bisection floor, so this is the integrator's share and scales with its
    /// tolerance). 0.02 px is four times the largest of these, and still catches a horizon stop that cuts into the photon region
    /// (the relative margin alone moves the prograde edge of a = 0.999 by 0.035–0.048 px) and, by three orders of magnitude, a
    /// mis-set boost (KerrObserverSuiteTests).
    /// </summary>
    public const double EdgeTolerance = 0.02;

    /// <summary>The shadow cases: several spins and inclinations with FIDO cameras, and two cameras on circular orbits.</summary>
    public static IReadOnlyList<KerrCameraSetup> ShadowSetups { get; } =
    [
        new("zamo a=0.5 r=10 i=90 Kerr", KerrChartKind.KerrSchild, 0.5, 10, 90, ObserverKind.Zamo, 1024),
        new("zamo a=0.9 r=8 i=60 Kerr", KerrChartKind.KerrSchild, 0.9, 8, 60, ObserverKind.Zamo, 1024),
        new("zamo a=0.999 r=6.03 i=90 Kerr", KerrChartKind.KerrSchild, 0.999, 6.03, 90, ObserverKind.Zamo, 1024),
        new("zamo a=0.999 r=6.03 i=30 Kerr", KerrChartKind.KerrSchild, 0.999, 6.03, 30, ObserverKind.Zamo, 1024),
        new("zamo a=0.999 r=6.03 i=90 KerrBL", KerrChartKind.CartesianBoyerLindquist, 0.999, 6.03, 90, ObserverKind.Zamo, 1024),
        new("circular a=0.999 r=6.03 Kerr", KerrChartKind.KerrSchild, 0.999, 6.03, 90, ObserverKind.Circular, 1024),
        new("circular a=0.9 r=8 KerrBL", KerrChartKind.CartesianBoyerLindquist, 0.9, 8, 90, ObserverKind.Circular, 1024),
    ];

    public SuiteResult Run()
    {
        var cases = new List<ValidationCase>();
        var plots = new List<Plot>();
        foreach (KerrCameraSetup setup in ShadowSetups)
        {
            cases.Add(ShadowEdge(setup.AimedAtShadow(), null, null, out Plot plot));
            plots.Add(plot);
        }
        cases.Add(DirectionMap());
        var images = new List<ValidationImage>();
        cases.AddRange(PhotonRing(plots, images));
        return new SuiteResult(Name, cases, plots, images);
    }

    /// <summary>The cameras of the direction ↔ (b, q) round trip: both charts, FIDO and orbiting, on and off the equator.</summary>
    public static IReadOnlyList<KerrCameraSetup> DirectionSetups { get; } =
    [
        new("zamo a=0.999 r=6.03 i=30 Kerr", KerrChartKind.KerrSchild, 0.999, 6.03, 30, ObserverKind.Zamo, 64),
        new("circular a=0.999 r=6.03 Kerr", KerrChartKind.KerrSchild, 0.999, 6.03, 90, ObserverKind.Circular, 64),
        new("zamo a=0.9 r=8 i=60 KerrBL", KerrChartKind.CartesianBoyerLindquist, 0.9, 8, 60, ObserverKind.Zamo, 64) { YawDegrees = 20 },
        new("circular a=0.999 r=6.03 KerrBL", KerrChartKind.CartesianBoyerLindquist, 0.999, 6.03, 90, ObserverKind.Circular, 64) { YawDegrees = -35 },
    ];

    /// <summary>Random look directions per camera of the round trip.</summary>
    public const int DirectionSamples = 256;

    /// <summary>
    /// Tolerance of the round trip. Both sides are closed-form algebra on O(1)–O(r²) quantities (the renderer's Gram–Schmidt
    /// tetrad and chart integrals, the oracle's Jacobians and FIDO formulas): rounding of ~10² operations, ~10⁻¹⁴, amplified in the
    /// inverse map by 1/|n_r| and 1/|n_θ| near turning points (√R, √Θ), which the samples keep above ~10⁻³. 10⁻⁹ is far above that
    /// and far below any wrong factor (α, ϖ, ω, a sign, the boost: ≥ 10⁻²).
    /// </summary>
    public const double DirectionTolerance = 1e-9;

    private ValidationCase DirectionMap()
    {
        var clock = Stopwatch.StartNew();
        double constants = 0, direction = 0, smallest = double.PositiveInfinity;
        int seed = 21;
        foreach (KerrCameraSetup setup in DirectionSetups)
        {
            var trip = new DirectionRoundTrip(setup.Expected(), DirectionSamples, seed++);
            TransportSelector.RunGeodesic(setup.Metric(), setup.Camera(90), trip);
            constants = Math.Max(constants, trip.WorstConstants);
            direction = Math.Max(direction, trip.WorstDirection);
            smallest = Math.Min(smallest, trip.SmallestComponent);
        }
        return new ValidationCase(Name, "direction-constants-round-trip",
            $"largest error over {DirectionSamples} random look directions × {DirectionSetups.Count} cameras: (b, q²) of the renderer's tetrad launch vs the oracle's, and look direction → (b, q²) → look direction",
            "James et al. 2015, app. A.1 (camera sky → FIDO → b, q) and its inverse; Carter's R, Θ; relativistic aberration",
            DirectionTolerance, Math.Max(constants, direction), 0, clock.Elapsed.TotalMilliseconds,
            string.Create(CultureInfo.InvariantCulture, $"constants {constants:E2}, directions {direction:E2}; smallest |n_r|, |n_θ| sampled {smallest:E1}; cameras: ")
            + string.Join("; ", DirectionSetups.Select(s => s.Name)));
    }

    /// <summary>
    /// One shadow case. <paramref name="renderObserver"/> and <paramref name="renderOrbitRadius"/> change only what the renderer
    /// is told (the oracle keeps the setup's camera): a test sets them wrong to show the case then fails.
    /// </summary>
    internal ValidationCase ShadowEdge(KerrCameraSetup setup, ObserverKind? renderObserver, double? renderOrbitRadius, out Plot plot)
    {
        var clock = Stopwatch.StartNew();
        ExpectedCamera expected = setup.Expected();
        double fov = setup.FieldOfView(expected);
        var film = new FilmMap(setup.Camera(fov));
        var curve = new CriticalCurve(expected, film);
        var probe = new EdgeProbe(film, curve, EdgeLines, EdgeResolution);
        TransportSelector.RunGeodesic(setup.Metric(renderObserver, renderOrbitRadius ?? 0), setup.Camera(fov), probe);
        double measured = probe.Anomalies > 0 ? double.PositiveInfinity : probe.WorstDistance;
        string moving = setup.Observer == ObserverKind.Circular
            ? string.Create(CultureInfo.InvariantCulture, $"on the prograde circular orbit, β = {expected.Beta:F4} relative to the FIDO")
            : "riding with the FIDO (ZAMO)";
        plot = EdgePlot(setup, film, curve, probe.Measured, fov);
        return new ValidationCase(Name, "shadow " + setup.Name,
            $"largest distance of the measured shadow edge ({EdgeLines} film lines, bisected to 1/{1 / EdgeResolution:F0} px) from the predicted one, pixels of a {setup.Resolution}² film",
            "spherical photon orbits (Bardeen 1973; Teo 2003) through the FIDO-frame direction formulas (James et al. 2015, app. A) and aberration",
            EdgeTolerance, measured, probe.Steps, clock.Elapsed.TotalMilliseconds,
            string.Create(CultureInfo.InvariantCulture, $"camera at BL r = {setup.Radius} M, inclination {setup.InclinationDegrees}°, {moving}, ")
            + string.Create(CultureInfo.InvariantCulture, $"turned {setup.YawDegrees}° from the hole towards the shadow's centre; ")
            + string.Create(CultureInfo.InvariantCulture, $"fovY {fov}° ({fov / setup.Resolution * 60:F2}′ per pixel at the centre)")
            + (probe.Anomalies > 0 ? $"; {probe.Anomalies} rays neither captured nor escaped, first: {probe.FirstAnomaly}" : ""));
    }

    /// <summary>
    /// The photon-ring camera: an a = 0.9 hole seen from r = 20 M at 17° from the spin axis (nearly face-on, so the disk's direct
    /// image stays outside the shadow), with a thin Keplerian disk from 6 M (outside the photon region, r ≤ 3.5 M) to 40 M.
    /// </summary>
    public static KerrCameraSetup RingSetup { get; } = new("zamo a=0.9 r=20 i=17 Kerr, disk 6–40 M", KerrChartKind.KerrSchild, 0.9, 20, 17,
        ObserverKind.Zamo, 256);

    /// <summary>Film lines of the photon-ring measurement.</summary>
    public const int RingLines = 32;

    /// <summary>Side of the film the whole frame pipeline renders for the ring case (BandRenderer; its mask is checked pixel by pixel).</summary>
    public const int RingFilmSide = 48;

    private IEnumerable<ValidationCase> PhotonRing(List<Plot> plots, List<ValidationImage> images)
    {
        var clock = Stopwatch.StartNew();
        KerrCameraSetup setup = RingSetup.AimedAtShadow();
        ExpectedCamera expected = setup.Expected();
        double fov = setup.FieldOfView(expected);
        var film = new FilmMap(setup.Camera(fov));
        var curve = new CriticalCurve(expected, film);
        MetricDesc metric = setup.Metric() with { Disk = new AccretionDiskDesc { InnerRadius = 6, OuterRadius = 40, Temperature = 9000, Intensity = 1.2 } };
        var probe = new PhotonRingProbe(film, curve, RingLines);
        TransportSelector.RunGeodesic(metric, setup.Camera(fov), probe);
        double ring = probe.Anomalies > 0 || probe.LinesWithoutRing > 0 || probe.LinesWithoutEdge > 0 ? double.PositiveInfinity : probe.WorstRing;
        string where = string.Create(CultureInfo.InvariantCulture, $"camera at BL r = {setup.Radius} M, inclination {setup.InclinationDegrees}°, ZAMO, fovY {fov}°, {setup.Resolution}² film");
        // The innermost ring must hug the critical curve: within one pixel at this resolution. Each higher-order image lies
        // ~e^{−π} as far out as the one before, so the first disk ray the 1/32-px steps meet beyond the shadow's edge is a high-order
        // image a small fraction of a pixel out (measured 0.07 px); a pixel is 7.7′ here. A ring a pixel or more away would mean
        // the disk crossings of winding rays, or the curve, are wrong.
        yield return new ValidationCase(Name, "photon-ring " + setup.Name,
            $"largest distance of the innermost disk ring (first disk ray outward from the shadow's edge, stepped by 1/32 px on {RingLines} film lines) from the critical curve, pixels",
            "spherical photon orbits (Teo 2003) seen through the FIDO frame (James et al. 2015, app. A): the n-th order disk images converge on the critical curve",
            1.0, ring, probe.Steps, clock.Elapsed.TotalMilliseconds,
            where + string.Create(CultureInfo.InvariantCulture, $"; shadow edge itself {probe.WorstEdge:E2} px from the curve")
            + (probe.LinesWithoutEdge > 0 ? $"; on {probe.LinesWithoutEdge} lines the shadow's edge was not within 2 px of the curve" : "")
            + (probe.LinesWithoutRing > 0 ? $"; {probe.LinesWithoutRing} lines found no disk ray within {PhotonRingProbe.Reach} px" : "")
            + (probe.Anomalies > 0 ? $"; {probe.Anomalies} rays neither captured, escaped nor on the disk" : ""));

        // The same camera through the whole frame pipeline (SnapshotBuilder → BandRenderer → RelativisticShading) at low resolution:
        // every pixel whose centre lies more than a pixel inside the critical curve must be shadow (horizon), every pixel more than
        // a pixel outside must not be.
        clock.Restart();
        var small = setup with { Resolution = RingFilmSide };
        var smallFilm = new FilmMap(small.Camera(fov));
        var smallCurve = new CriticalCurve(expected, smallFilm);
        var scene = new SceneDescription
        {
            Name = "kerr-observers photon ring", Camera = small.Camera(fov), Metric = metric,
            Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = new Double3(0.015, 0.02, 0.04) },
        };
        var stats = new RenderStats();
        FilmBuffer rendered = FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 1 }, stats);
        int wrong = 0, inside = 0, disk = 0;
        for (int py = 0; py < rendered.Height; py++)
            for (int px = 0; px < rendered.Width; px++)
            {
                double x = px + 0.5, y = py + 0.5;
                (double cx, double cy) = smallCurve.Centre;
                double dx = x - cx, dy = y - cy, r = Math.Sqrt(dx * dx + dy * dy);
                double edge = r > 0 ? smallCurve.RadiusAlong(dx / r, dy / r) : double.PositiveInfinity;
                double margin = smallCurve.DistanceTo(x, y);
                bool horizon = rendered.Termination[py * rendered.Width + px] == (byte)TerminationCode.Horizon;
                if (rendered.Termination[py * rendered.Width + px] == (byte)TerminationCode.Hit) disk++;
                if (r < edge) inside++;
                if (margin > 1 && horizon != (r < edge)) wrong++;
            }
        images.Add(RingImage(rendered, smallCurve));
        yield return new ValidationCase(Name, "photon-ring film " + setup.Name,
            $"pixels of a {RingFilmSide}² render (whole frame pipeline) whose shadow/no-shadow contradicts the critical curve by more than a pixel",
            "the same critical curve; BandRenderer's termination AOV", 0, wrong, stats.Steps, clock.Elapsed.TotalMilliseconds,
            $"{inside} pixel centres inside the curve, {disk} pixels on the disk");
        plots.Add(RingPlot(setup, film, curve, probe, fov));
    }

    /// <summary>The render, enlarged 4× (each pixel a 4 × 4 block), with the predicted curve drawn over it one enlarged pixel wide.</summary>
    private static ValidationImage RingImage(FilmBuffer film, CriticalCurve curve)
    {
        const int zoom = 4;
        byte[] rgb = ToneMapper.Map(film.Radiance, new ToneMapSettings(1, ToneCurve.AcesFitted), out _);
        int w = film.Width * zoom, h = film.Height * zoom;
        byte[] big = new byte[3 * w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
                Array.Copy(rgb, 3 * ((y / zoom) * film.Width + x / zoom), big, 3 * (y * w + x), 3);
        foreach (var (x, y) in curve.Points)
        {
            int px = (int)Math.Floor(x * zoom), py = (int)Math.Floor(y * zoom);
            if (px < 0 || py < 0 || px >= w || py >= h) continue;
            int i = 3 * (py * w + px);
            big[i] = 255; big[i + 1] = 40; big[i + 2] = 40;
        }
        return new ValidationImage("kerr-observers-photon-ring",
            $"Thin disk (6–40 M) around a = 0.9, seen from r = 20 M at 17°: a {film.Width}² render through the whole frame pipeline, shown 4× enlarged; red: the predicted critical curve",
            PngEncoder.Encode(big, w, h, 3));
    }

    private static Plot RingPlot(KerrCameraSetup setup, FilmMap film, CriticalCurve curve, PhotonRingProbe probe, double fov)
    {
        double hx = film.Width / 2.0, hy = film.Height / 2.0;
        var predicted = new List<(double, double)>();
        int stride = Math.Max(1, curve.Points.Count / 400);
        for (int i = 0; i < curve.Points.Count; i += stride) predicted.Add((curve.Points[i].X - hx, hy - curve.Points[i].Y));
        predicted.Add((curve.Points[^1].X - hx, hy - curve.Points[^1].Y));
        List<(double, double)> Film(IReadOnlyList<(double X, double Y)> p) => p.Select(q => (q.X - hx, hy - q.Y)).ToList();
        return new Plot("kerr-photon-ring",
            string.Create(CultureInfo.InvariantCulture, $"Photon ring, {setup.Name}: critical curve, measured shadow edge and innermost disk ring, {setup.Resolution}² film, fovY {fov}°"),
            "film x (px from centre)", "film y (px from centre)", false, false,
            [new PlotSeries("predicted: critical curve", predicted), new PlotSeries("measured: shadow edge", Film(probe.Edge), Markers: true),
             new PlotSeries("measured: innermost disk ring", Film(probe.Ring), Markers: true)])
        { EqualAspect = true };
    }

    /// <summary>Measured and predicted edges overlaid, in film pixels from the centre (x right, y up), equal scales.</summary>
    private static Plot EdgePlot(KerrCameraSetup setup, FilmMap film, CriticalCurve curve, IReadOnlyList<(double X, double Y)> measured, double fov)
    {
        double hx = film.Width / 2.0, hy = film.Height / 2.0;
        var predicted = new List<(double, double)>();
        int stride = Math.Max(1, curve.Points.Count / 400);
        for (int i = 0; i < curve.Points.Count; i += stride) predicted.Add((curve.Points[i].X - hx, hy - curve.Points[i].Y));
        predicted.Add((curve.Points[^1].X - hx, hy - curve.Points[^1].Y));
        var points = measured.Select(p => (p.X - hx, hy - p.Y)).ToList();
        return new Plot("kerr-shadow-" + setup.Name.Replace(' ', '-').Replace('=', '-'),
            string.Create(CultureInfo.InvariantCulture, $"Shadow edge, {setup.Name}: predicted (spherical photon orbits) and measured (renderer), {setup.Resolution}² film, fovY {fov}°"),
            "film x (px from centre)", "film y (px from centre)", false, false,
            [new PlotSeries("predicted: critical curve", predicted), new PlotSeries("measured: capture boundary", points, Markers: true)])
        { EqualAspect = true };
    }
}
