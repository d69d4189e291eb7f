using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// What a mouth's ball does to a ray, as a function of its impact parameter b alone (the wormhole is spherically
/// symmetric, so a ray stays in the plane of its entry point and direction): whether it passes the throat (b below the
/// throat radius r(0), the critical impact parameter), the azimuth Δψ it sweeps in that plane between entering and
/// leaving the ball, and its path length there. Tabulated once per wormhole by tracing rays through the chart with the
/// per-ray transport, checked against more traced rays and refined until it meets <see cref="Tolerance"/>; the tabled
/// passage's O(1) look-up in place of a ray's integration.
/// </summary>
/// <remarks>
/// Grid per branch (b &lt; b_c crossing, b_c &lt; b ≤ R turning back): <see cref="UniformPoints"/> uniform in b, and
/// <see cref="PointsPerDecade"/> per decade in |b − b_c| from half the branch down to 1e-6 of it, where Δψ diverges like a
/// power of |b − b_c| (the cylinder's and the flare's near-circular orbits). A turned-back ray's values are stored less
/// those of the straight chord (2 acos(b/R), 2√(R² − b²)), whose square-root edge at b = R no polynomial follows; what is
/// left vanishes smoothly there. Interpolation is cubic (four nearest points) in b, and in log–log within the critical
/// half (exact for a pure power law). Then every cell's midpoint is traced: where the table misses it by more than
/// <see cref="Tolerance"/>·max(1, value) the midpoint joins the table, for at most <see cref="RefineRounds"/> rounds; the
/// largest miss over all midpoints, against the final table, is <see cref="MaxSweepError"/> / <see cref="MaxLengthError"/>.
/// Closer to b_c than the grid (|b − b_c| below 1e-6 of the branch) the last two points' power law is used, unchecked.
/// Built on the calling thread (the transport builds it at its first ball visit): a few hundred rays, deterministic
/// whatever the render's thread count.
/// </remarks>
public sealed class ThroatDeflection
{
    private readonly Branch _cross, _turn;

    /// <summary>The critical impact parameter b_c = r(0) and the ball radius R (chart units).</summary>
    public double Critical { get; }
    public double MouthRadius { get; }
    /// <summary>Largest |table − traced ray| of Δψ (rad) over the check rays at the cells' midpoints.</summary>
    public double MaxSweepError { get; }
    /// <summary>Largest |table − traced ray| of the path length in the ball (chart units) over the check rays.</summary>
    public double MaxLengthError { get; }
    /// <summary>Whether every check ray is within <see cref="Tolerance"/> (false only when <see cref="RefineRounds"/> ran out).</summary>
    public bool MeetsTolerance { get; }
    /// <summary>Table points of both branches, and rays traced to build and check them.</summary>
    public int Points => _cross.B.Count + _turn.B.Count;
    public int TracedRays { get; }

    /// <summary>Points per branch, uniform in b.</summary>
    public const int UniformPoints = 64;
    /// <summary>Points per decade of |b − b_c| near the critical impact parameter, from half the branch (10^(−5/16)) to 1e-6 of it.</summary>
    public const int PointsPerDecade = 8, Decades = 6;
    /// <summary>
    /// Relative miss allowed at a check ray, of Δψ in rad (and of the length in chart units) times max(1, |value|): 1e-6 rad
    /// is 1/1,000 of a pixel of a 1920-pixel, 55° view, and above the integrated rays' own step-to-step scatter at the
    /// atlas's default tolerance 1e-9 (so refinement does not chase the integrator's noise).
    /// </summary>
    public const double Tolerance = 1e-6;
    /// <summary>Most refinement rounds (each halves the failing cells), and most check rays per branch as a multiple of its cells.</summary>
    public const int RefineRounds = 12, CheckRaysPerCell = 4;
    private const double ClusterFraction = 0.5;

    private ThroatDeflection(double critical, double mouthRadius, Branch cross, Branch turn, double sweepError, double lengthError, bool meets, int traced)
    {
        Critical = critical; MouthRadius = mouthRadius; _cross = cross; _turn = turn;
        MaxSweepError = sweepError; MaxLengthError = lengthError; MeetsTolerance = meets; TracedRays = traced;
    }

    /// <summary>
    /// The table of <paramref name="chart"/>'s wormhole, tracing each grid ray with the integrator at
    /// <paramref name="settings"/>; tables are kept per profile, mouth radius and settings, so a frame's films and a frame
    /// sequence build each once.
    /// </summary>
    public static ThroatDeflection Of<TProfile, TIntegrator>(in WormholeChart<TProfile> chart, GeodesicSettings settings)
        where TProfile : struct, IWormholeProfile where TIntegrator : struct, IIntegrator<RayState4>
    {
        var key = (chart.Metric.Profile, chart.MouthRadius, typeof(TIntegrator), settings);
        if (Cache.TryGetValue(key, out ThroatDeflection? table)) return table;
        table = Build<TProfile, TIntegrator>(in chart, settings);
        if (Cache.Count >= CacheSize) Cache.Clear();
        Cache[key] = table;
        return table;
    }

    private const int CacheSize = 32;
    private static readonly System.Collections.Concurrent.ConcurrentDictionary<object, ThroatDeflection> Cache = new();

    /// <summary>Tables <paramref name="chart"/>'s wormhole by tracing each grid and check ray with the integrator at <paramref name="settings"/>.</summary>
    public static ThroatDeflection Build<TProfile, TIntegrator>(in WormholeChart<TProfile> chart, GeodesicSettings settings)
        where TProfile : struct, IWormholeProfile where TIntegrator : struct, IIntegrator<RayState4>
    {
        double critical = chart.Metric.Profile.Radius(0, out _), r = chart.MouthRadius;
        // One wormhole with both mouths at the origin of their universes, unit scale: world = mouth frame = chart lengths;
        // the escape sphere just beyond the ball, so a ray's final state is where it left the ball.
        var lone = new WormholeChart<TProfile>(chart.Metric.Profile, r, MouthPlacement.At(0, Double3.Zero), MouthPlacement.At(1, Double3.Zero));
        var graph = new WormholeSceneGraph<TProfile>(2, [lone]);
        var transport = new WormholeAtlasTransport<TProfile, TIntegrator>(graph, settings, 0, 1, r * (1 + 1e-9));
        var cross = new Branch(critical, 0, r);
        var turn = new Branch(critical, r, r);
        int traced = 0;
        (double sweep, double length, bool meets) = (0, 0, true);
        foreach (Branch branch in (ReadOnlySpan<Branch>)[cross, turn])
        {
            foreach (double b in Grid(critical, branch.Far)) { branch.Add(b, TraceOne(transport, b, r)); traced++; }
            (double s, double l, bool ok, int rays) = branch.Refine(b => TraceOne(transport, b, r));
            sweep = Math.Max(sweep, s); length = Math.Max(length, l); meets &= ok; traced += rays;
        }
        return new ThroatDeflection(critical, r, cross, turn, sweep, length, meets, traced);
    }

    /// <summary>
    /// The passage of a ray of impact parameter <paramref name="b"/> (clamped to [0, R]): true when it passes the throat;
    /// <paramref name="sweep"/> the azimuth it turns through about the centre (≥ 0, in the sense of its angular momentum),
    /// <paramref name="length"/> its path length in the ball (chart units).
    /// </summary>
    public bool Passage(double b, out double sweep, out double length)
    {
        b = Math.Clamp(b, 0, MouthRadius);
        bool crosses = b < Critical;
        (crosses ? _cross : _turn).Interpolate(b, out sweep, out length);
        return crosses;
    }

    /// <summary>
    /// Impact parameters of one branch between <paramref name="critical"/> and <paramref name="far"/> (0 or R), the critical
    /// end excluded, the far end included: uniform, plus a geometric cluster towards the critical end.
    /// </summary>
    private static SortedSet<double> Grid(double critical, double far)
    {
        var set = new SortedSet<double>();
        for (int j = 1; j <= UniformPoints; j++) set.Add(critical + (far - critical) * j / UniformPoints);
        for (int k = 3; k <= PointsPerDecade * Decades; k++) set.Add(critical + (far - critical) * Math.Pow(10, -(double)k / PointsPerDecade));
        return set;
    }

    /// <summary>Δψ and path length of the ray of impact parameter b through a lone ball of radius r at the origin.</summary>
    private static (double Sweep, double Length) TraceOne<TProfile, TIntegrator>(WormholeAtlasTransport<TProfile, TIntegrator> transport, double b, double r)
        where TProfile : struct, IWormholeProfile where TIntegrator : struct, IIntegrator<RayState4>
    {
        // Enter at (−√(R² − b²), b, 0) moving +x, a hair outside the ball: angular momentum −b ẑ, so the azimuth falls.
        var entry = new Double3(-Math.Sqrt(Math.Max(0, (r - b) * (r + b))), b, 0);
        var sink = new SweepSink { Previous = entry * (1 + 1e-13) };
        NoCrossings none = default;
        AtlasResult result = transport.Trace(new RayState3(entry * (1 + 1e-13), Double3.UnitX), 0, ref sink, ref none);
        // The chart's last step may end beyond the ball (it stops on the first step out); the exterior is flat, so the
        // ray left the ball where its final straight line meets the sphere: go back to it.
        Double3 end = result.Transport.Final.Position, direction = result.Transport.Final.Direction;
        double along = Double3.Dot(end, direction), back = along - Math.Sqrt(Math.Max(0, along * along - (end.LengthSquared() - r * r)));
        Double3 exit = end - direction * back;
        double overshoot = Math.Atan2(exit.X * end.Y - exit.Y * end.X, exit.X * end.X + exit.Y * end.Y);
        return (-(sink.Swept - overshoot), result.Transport.Final.PathLength - back);
    }

    /// <summary>Sums the signed azimuth (about +z) between consecutive segment ends: the unwrapped sweep of the ray.</summary>
    private struct SweepSink : ISegmentSink
    {
        public Double3 Previous;
        public double Swept;

        public bool Accept(in RaySeg segment)
        {
            Swept += Math.Atan2(Previous.X * segment.B.Y - Previous.Y * segment.B.X, Previous.X * segment.B.X + Previous.Y * segment.B.Y);
            Previous = segment.B;
            return true;
        }
    }

    /// <summary>
    /// One branch's points, ascending in b, with Δψ and length less the straight chord's on the turning branch
    /// (<see cref="Chord"/>), interpolated cubically in b or, near b_c, in log–log.
    /// </summary>
    private sealed class Branch(double critical, double far, double radius)
    {
        public readonly List<double> B = [], Sweep = [], Length = [];
        // Logarithms of |b − b_c| and of the stored values (NaN where not positive), for the log–log cubic.
        private readonly List<double> _logGap = [], _logSweep = [], _logLength = [];
        public double Far => far;
        private readonly bool _turning = far > critical;

        /// <summary>The straight chord's sweep and length at impact parameter b on the turning branch (zero on the crossing one).</summary>
        private (double Sweep, double Length) Chord(double b) =>
            _turning ? (2 * Math.Acos(Math.Min(1, b / radius)), 2 * Math.Sqrt(Math.Max(0, (radius - b) * (radius + b)))) : (0, 0);

        public void Add(double b, (double Sweep, double Length) traced)
        {
            int i = B.BinarySearch(b);
            if (i >= 0) return;
            i = ~i;
            (double cs, double cl) = Chord(b);
            B.Insert(i, b); Sweep.Insert(i, traced.Sweep - cs); Length.Insert(i, traced.Length - cl);
            _logGap.Insert(i, Math.Log(Gap(b)));
            _logSweep.Insert(i, Sweep[i] > 0 ? Math.Log(Sweep[i]) : double.NaN);
            _logLength.Insert(i, Length[i] > 0 ? Math.Log(Length[i]) : double.NaN);
        }

        public void Interpolate(double b, out double sweep, out double length)
        {
            Residual(b, out sweep, out length);
            (double cs, double cl) = Chord(b);
            sweep += cs; length += cl;
        }

        private double Gap(double b) => Math.Abs(b - critical);

        private void Residual(double b, out double sweep, out double length)
        {
            int n = B.Count, i = B.BinarySearch(b);
            if (i >= 0) { sweep = Sweep[i]; length = Length[i]; return; }
            int hi = ~i;
            // Closer to b_c than the grid: the power law of its two closest points (crossing: the last index is nearest).
            int near = _turning ? 0 : n - 1, next = _turning ? 1 : n - 2;
            if (_turning ? hi == 0 : hi == n)
            {
                double u = (Math.Log(Gap(b)) - _logGap[near]) / (_logGap[next] - _logGap[near]);
                sweep = Sweep[near] * Math.Pow(Sweep[next] / Sweep[near], u);
                length = Length[near] * Math.Pow(Length[next] / Length[near], u);
                return;
            }
            int first = Math.Clamp(hi - 2, 0, n - 4);
            double range = Math.Abs(far - critical);
            bool logLog = true;
            for (int k = first; k < first + 4; k++)
                logLog &= Gap(B[k]) <= ClusterFraction * range && Sweep[k] > 0 && Length[k] > 0;
            if (logLog)
            {
                double x = Math.Log(Gap(b));
                sweep = Math.Exp(Cubic(_logGap, _logSweep, first, x));
                length = Math.Exp(Cubic(_logGap, _logLength, first, x));
                return;
            }
            sweep = Cubic(B, Sweep, first, b);
            length = Cubic(B, Length, first, b);
        }

        /// <summary>The cubic through the four points first … first + 3 of (x, y) at <paramref name="at"/> (Lagrange's form).</summary>
        private static double Cubic(List<double> x, List<double> y, int first, double at)
        {
            double total = 0;
            for (int j = first; j < first + 4; j++)
            {
                double weight = 1, xj = x[j];
                for (int m = first; m < first + 4; m++) if (m != j) weight *= (at - x[m]) / (xj - x[m]);
                total += weight * y[j];
            }
            return total;
        }

        /// <summary>
        /// Traces each cell's midpoint (geometric in |b − b_c| within the critical half) and adds those the table misses by
        /// more than the tolerance, round by round; then the largest miss of all check rays against the final table.
        /// </summary>
        public (double Sweep, double Length, bool Meets, int Rays) Refine(Func<double, (double Sweep, double Length)> trace)
        {
            var checks = new List<(double B, double Sweep, double Length)>();
            var cells = new List<(double Lo, double Hi)>();
            for (int k = 0; k + 1 < B.Count; k++) cells.Add((B[k], B[k + 1]));
            // The crossing branch's far end is b = 0 (a radial ray), which the uniform grid holds; so does the turning branch's R.
            int rays = 0, budget = CheckRaysPerCell * cells.Count;
            bool meets = true;
            for (int round = 0; cells.Count > 0; round++)
            {
                var failed = new List<(double B, (double, double) Traced, double Lo, double Hi)>();
                foreach ((double lo, double hi) in cells)
                {
                    double range = Math.Abs(far - critical);
                    double mid = Math.Max(Gap(lo), Gap(hi)) <= ClusterFraction * range
                        ? critical + Math.Sign(far - critical) * Math.Sqrt(Gap(lo) * Gap(hi)) : 0.5 * (lo + hi);
                    (double s, double l) = trace(mid);
                    rays++;
                    checks.Add((mid, s, l));
                    if (Miss(mid, s, l) > 1) failed.Add((mid, (s, l), lo, hi));
                }
                cells.Clear();
                if (round == RefineRounds || rays + 2 * failed.Count > budget) { meets = failed.Count == 0; break; }
                foreach ((double mid, (double, double) traced, double lo, double hi) in failed)
                {
                    Add(mid, traced);
                    cells.Add((lo, mid)); cells.Add((mid, hi));
                }
            }
            double sweepError = 0, lengthError = 0;
            foreach ((double b, double s, double l) in checks)
            {
                Interpolate(b, out double ts, out double tl);
                sweepError = Math.Max(sweepError, Math.Abs(ts - s));
                lengthError = Math.Max(lengthError, Math.Abs(tl - l));
                meets &= Miss(b, s, l) <= 1;
            }
            return (sweepError, lengthError, meets, rays);
        }

        /// <summary>The table's miss of a traced ray in units of the tolerance (the larger of sweep and length).</summary>
        private double Miss(double b, double sweep, double length)
        {
            Interpolate(b, out double ts, out double tl);
            return Math.Max(Math.Abs(ts - sweep) / (Tolerance * Math.Max(1, Math.Abs(sweep))), Math.Abs(tl - length) / (Tolerance * Math.Max(1, Math.Abs(length))));
        }
    }
}
