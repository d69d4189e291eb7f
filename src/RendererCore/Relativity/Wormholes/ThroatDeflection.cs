using System;
using System.Collections.Generic;
using System.Threading.Tasks;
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
/// per-ray transport, and interpolated: throat compositing's O(1) passage in place of a ray's integration.
/// </summary>
/// <remarks>
/// Grid per branch (b &lt; b_c crossing, b_c &lt; b ≤ R turning back): 256 points uniform in b, and 16 per decade in
/// |b − b_c| from half the branch down to 1e-6 of it, where Δψ diverges like a power of |b − b_c| (the cylinder's
/// and flare's near-circular orbits). Interpolation is linear in b, and linear in log–log within that half (exact for
/// a pure power law). b = R is the grazing ray (Δψ = 0).
/// </remarks>
public sealed class ThroatDeflection
{
    private readonly double[] _crossB, _crossSweep, _crossLength, _turnB, _turnSweep, _turnLength;

    /// <summary>The critical impact parameter b_c = r(0) and the ball radius R (chart units).</summary>
    public double Critical { get; }
    public double MouthRadius { get; }

    private ThroatDeflection(double critical, double mouthRadius, double[][] cross, double[][] turn)
    {
        Critical = critical; MouthRadius = mouthRadius;
        (_crossB, _crossSweep, _crossLength) = (cross[0], cross[1], cross[2]);
        (_turnB, _turnSweep, _turnLength) = (turn[0], turn[1], turn[2]);
    }

    /// <summary>Points per branch, uniform in b.</summary>
    public const int UniformPoints = 256;
    /// <summary>
    /// Points per decade of |b − b_c| near the critical impact parameter, from half the branch (10^(−5/16)) to 1e-6 of it,
    /// where a ray already winds ~30 times round the throat; closer ones follow the power law of the last two.
    /// </summary>
    public const int PointsPerDecade = 16, Decades = 6;
    private const double ClusterFraction = 0.5;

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

    /// <summary>Tables <paramref name="chart"/>'s wormhole by tracing each grid ray with the integrator at <paramref name="settings"/>.</summary>
    public static ThroatDeflection Build<TProfile, TIntegrator>(in WormholeChart<TProfile> chart, GeodesicSettings settings)
        where TProfile : struct, IWormholeProfile where TIntegrator : struct, IIntegrator<RayState4>
    {
        double critical = chart.Metric.Profile.Radius(0, out _), r = chart.MouthRadius;
        // One wormhole with both mouths at the origin of their universes, unit scale: world = mouth frame = chart lengths;
        // the escape sphere just beyond the ball, so a ray's final state is where it left the ball.
        var lone = new WormholeChart<TProfile>(chart.Metric.Profile, r, MouthPlacement.At(0, Double3.Zero), MouthPlacement.At(1, Double3.Zero));
        var graph = new WormholeSceneGraph<TProfile>(2, [lone]);
        var transport = new WormholeAtlasTransport<TProfile, TIntegrator>(graph, settings, 0, 1, r * (1 + 1e-9));
        double[] crossB = Grid(critical, 0), turnB = Grid(critical, r);
        return new ThroatDeflection(critical, r, Trace(transport, crossB, r), Trace(transport, turnB, r));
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
        (double[] bs, double[] sw, double[] len) = crosses ? (_crossB, _crossSweep, _crossLength) : (_turnB, _turnSweep, _turnLength);
        int i = Array.BinarySearch(bs, b);
        if (i >= 0) { sweep = sw[i]; length = len[i]; return crosses; }
        int hi = ~i;
        // Closer to b_c than the grid: the power law of its two closest points (crossing: index 0 is the far end).
        if (crosses ? hi == bs.Length : hi == 0)
        {
            int near = crosses ? bs.Length - 1 : 0, next = crosses ? near - 1 : 1;
            double u = Math.Log(Math.Abs(b - Critical) / Math.Abs(bs[near] - Critical)) / Math.Log(Math.Abs(bs[next] - Critical) / Math.Abs(bs[near] - Critical));
            sweep = sw[near] * Math.Pow(sw[next] / sw[near], u);
            length = len[near] * Math.Pow(len[next] / len[near], u);
            return crosses;
        }
        if (hi == 0) { sweep = sw[0]; length = len[0]; return crosses; }
        if (hi == bs.Length) { sweep = sw[^1]; length = len[^1]; return crosses; }
        double g0 = Math.Abs(bs[hi - 1] - Critical), g1 = Math.Abs(bs[hi] - Critical), range = crosses ? Critical : MouthRadius - Critical;
        if (Math.Max(g0, g1) <= ClusterFraction * range && sw[hi - 1] > 0 && sw[hi] > 0)
        {
            // Near b_c sweep and length grow like a power of |b − b_c|: straight lines in log–log.
            double u = Math.Log(Math.Abs(b - Critical) / g0) / Math.Log(g1 / g0);
            sweep = sw[hi - 1] * Math.Pow(sw[hi] / sw[hi - 1], u);
            length = len[hi - 1] * Math.Pow(len[hi] / len[hi - 1], u);
            return crosses;
        }
        double t = (b - bs[hi - 1]) / (bs[hi] - bs[hi - 1]);
        sweep = sw[hi - 1] + t * (sw[hi] - sw[hi - 1]);
        length = len[hi - 1] + t * (len[hi] - len[hi - 1]);
        return crosses;
    }

    /// <summary>
    /// Ascending impact parameters of one branch between <paramref name="critical"/> and <paramref name="far"/> (0 or R),
    /// the critical end excluded, the far end included: uniform, plus a geometric cluster towards the critical end.
    /// </summary>
    private static double[] Grid(double critical, double far)
    {
        var set = new SortedSet<double>();
        for (int j = 1; j <= UniformPoints; j++) set.Add(critical + (far - critical) * j / UniformPoints);
        for (int k = 5; k <= PointsPerDecade * Decades; k++) set.Add(critical + (far - critical) * Math.Pow(10, -(double)k / PointsPerDecade));
        return [.. set];
    }

    private static double[][] Trace<TProfile, TIntegrator>(WormholeAtlasTransport<TProfile, TIntegrator> transport, double[] bs, double r)
        where TProfile : struct, IWormholeProfile where TIntegrator : struct, IIntegrator<RayState4>
    {
        double[] sweep = new double[bs.Length];
        double[] length = new double[bs.Length];
        Parallel.For(0, bs.Length, j =>
        {
            double b = bs[j];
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
            sweep[j] = -(sink.Swept - overshoot);
            length[j] = result.Transport.Final.PathLength - back;
        });
        return [bs, sweep, length];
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
}
