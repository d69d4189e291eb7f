using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// The RadiusBound of a geodesic segment, from the step's own data (derivation and assumptions: docs/GEOMETRY.md,
/// "Geodesic segments"). The integrator's dense output has degree ≤ 4 in θ, so its five samples fix the chart path
/// exactly as a <see cref="BernsteinQuartic"/>. Cartesian charts: the path's distance from the chord is at most its
/// control points' (convex hull). Spherical charts (scene point R(x¹)·n(x², x³)): the lesser of sup|X″|/8 and
/// the scene quartic's hull plus its nodal remainder sup|X″ − Q″|/128, with sup|X″| bounded over the step's chart box.
/// Methods whose dense output is a low-order fallback (RK4, RKF45) are also covered by the quartic Hermite model of
/// the step (x, k and dk/dλ at its start, x and k at its end), which follows the exact path to O(h⁵) where the
/// fallback is off by O(h³). Adaptive methods add the tolerance allowance: the error norm ≤ 1 means
/// |δxⁱ| ≤ tol·(1 + max(|x₀ⁱ|, |x₁ⁱ|)), mapped to scene length.
/// </summary>
public static class GeodesicEnvelope
{
    /// <summary>
    /// The envelope radius of segment <paramref name="s"/>, the emitted part of the integrator's last step;
    /// <paramref name="length"/> is its arc length estimate (for the rounding slack).
    /// </summary>
    public static double Radius<TMetric, TIntegrator>(in TMetric metric, ref TIntegrator integrator, in SegmentSamples s,
        double tolerance, double length)
        where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
    {
        // Read off the instance: default(TIntegrator) would zero a whole integrator (DOPRI5: ~1 KB) for each flag.
        bool lowOrder = !integrator.HasDenseOutput, estimated = integrator.HasErrorEstimate;
        if (metric.Chart == MetricChart.Cartesian && !lowOrder)
            return CartesianRadius(ref integrator, s.A, s.P1, s.P2, s.P3, s.B, s.Theta, tolerance, length);
        RayState4 start = integrator.Interpolate(0);
        if (s.Theta < 1)
        {
            RayState4 whole = integrator.Interpolate(1);
            return General(in metric, in s, in start, in whole, lowOrder, estimated, tolerance, length);
        }
        return General(in metric, in s, in start, in s.S4, lowOrder, estimated, tolerance, length);
    }

    /// <summary>
    /// <see cref="Radius"/> for a Cartesian chart and a dense output of the method's own order (DOPRI5 on Kerr–Schild,
    /// the renderer's default), from the five scene samples alone (A, p1, p2, p3, B at u = 0, ¼, ½, ¾, 1 of
    /// θ ∈ [0, <paramref name="theta"/>]): the hull of the quartic through them plus, for adaptive methods, the
    /// tolerance allowance. Kept apart so the transport's hot path holds no sampled states.
    /// </summary>
    public static double CartesianRadius<TIntegrator>(ref TIntegrator integrator, Double3 a, Double3 p1, Double3 p2, Double3 p3,
        Double3 b, double theta, double tolerance, double length) where TIntegrator : struct, IIntegrator<RayState4>
    {
        double allowance = 0;
        if (integrator.HasErrorEstimate)
        {
            // The controller's error scale is set by the whole step's ends, also when only part of it is emitted.
            Double3 end = theta < 1 ? SegmentSamples.Spatial(integrator.Interpolate(1).X) : b;
            allowance = tolerance * ToleranceScale(a, end).Length();
        }
        return WithSlack(BernsteinQuartic.ChordDeviationBound(a, p1, p2, p3, b), allowance, length);
    }

    private static double WithSlack(double deviation, double allowance, double length) =>
        (deviation + allowance) * (1 + EnvelopeBound.RelativeSlack) + EnvelopeBound.AbsoluteSlack * (1 + length);

    /// <summary>Spherical charts, and the low-order dense outputs in any chart; <paramref name="stepEnd"/> is the whole step's end.</summary>
    private static double General<TMetric>(in TMetric metric, in SegmentSamples s, in RayState4 start, in RayState4 stepEnd,
        bool lowOrder, bool estimated, double tolerance, double length) where TMetric : struct, IMetricField
    {
        Double3 x0 = SegmentSamples.Spatial(in start.X), x1 = SegmentSamples.Spatial(in stepEnd.X);
        double deviation, allowance = 0;
        if (metric.Chart == MetricChart.Cartesian)
        {
            deviation = Math.Max(BernsteinQuartic.ChordDeviationBound(s.A, s.P1, s.P2, s.P3, s.B),
                HermiteModel(in s, in start, in stepEnd).HullDistanceToSegment(s.A, s.B));
            if (estimated) allowance = tolerance * ToleranceScale(x0, x1).Length();
        }
        else
        {
            BernsteinQuartic path = s.ChartPath(in start), model = lowOrder ? HermiteModel(in s, in start, in stepEnd) : path;
            var box = SphericalBox.Of(in metric, Double3.Min(path.Min(), model.Min()), Double3.Max(path.Max(), model.Max()));
            deviation = SphericalDeviation(in box, in path, in s);
            // |F(model) − F(path)| ≤ sup|DF|·|model − path| on the box, which holds both curves and the segments between them.
            if (lowOrder) deviation += box.Stretch(MaxAbsDifference(in model, in path));
            if (estimated) allowance = box.Stretch(ToleranceScale(x0, x1) * tolerance);
        }
        return WithSlack(deviation, allowance, length);
    }

    /// <summary>
    /// The quartic in θ with the step's x, dx/dθ = h·k and d²x/dθ² = h²·dk/dλ at θ = 0 and x, h·k at θ = 1, restricted
    /// to the emitted part. dk/dλ(0) = f(y0)ᵏ is read off the dense output's k, which leaves θ = 0 with slope h·f(y0)ᵏ
    /// (true of DOPRI5's extension and of the start-slope fallback), so no derivative is evaluated again.
    /// </summary>
    private static BernsteinQuartic HermiteModel(in SegmentSamples s, in RayState4 start, in RayState4 stepEnd)
    {
        double h = stepEnd.Lambda - start.Lambda;
        Double3 k0 = SegmentSamples.Spatial(in start.K);
        // On u = θ/Theta the momentum's first Bernstein difference is (Theta/4)·dk/dθ(0), and d²x/dθ² = h·dk/dθ.
        Double3 acceleration = (s.ChartMomentum(in start).P1 - k0) * (4 * h / s.Theta);
        var full = BernsteinQuartic.FromHermite(SegmentSamples.Spatial(in start.X), k0 * h, acceleration,
            SegmentSamples.Spatial(in stepEnd.X), SegmentSamples.Spatial(in stepEnd.K) * h);
        return s.Theta >= 1 ? full : full.Left(s.Theta);
    }

    /// <summary>
    /// Scene deviation of X(u) = R(ρ)·n(ϑ, φ) from its chord, for the chart path (ρ, ϑ, φ)(u). In the orthonormal
    /// frame (n, e_ϑ, e_φ), X″ = [R″ρ′² + R′ρ″ − R(ϑ′² + sin²ϑ φ′²)] n + [2R′ρ′ϑ′ + Rϑ″ − R sinϑ cosϑ φ′²] e_ϑ
    /// + [2R′ρ′ sinϑ φ′ + 2R cosϑ ϑ′φ′ + R sinϑ φ″] e_φ; each term is bounded by sups over the box and over the
    /// derivatives' control points. Then g = X − chord has g(0) = g(1) = 0 and |g″| ≤ S, so |g| ≤ S/8; and with Q the
    /// scene quartic through the five samples, X − Q vanishes at u = i/4, so |X − Q| ≤ sup|X″ − Q″|·(¼)²/8.
    /// </summary>
    private static double SphericalDeviation(in SphericalBox box, in BernsteinQuartic path, in SegmentSamples s)
    {
        double bend = SceneBendBound(in box, in path);
        BernsteinQuartic scene = s.ScenePath();
        double nodal = BernsteinQuartic.ChordDeviationBound(s.A, s.P1, s.P2, s.P3, s.B) + (bend + scene.MaxSecondDerivativeLength()) / 128;
        return Math.Min(bend / 8, nodal);
    }

    /// <summary>S ≥ sup|X″| over u ∈ [0, 1] for the scene curve X = F(path), path inside <paramref name="box"/>.</summary>
    internal static double SceneBendBound(in SphericalBox box, in BernsteinQuartic path)
    {
        Double3 d1 = path.MaxAbsFirstDerivative(), d2 = path.MaxAbsSecondDerivative();
        double radial = box.Bend * d1.X * d1.X + box.Slope * d2.X + box.Radius * (d1.Y * d1.Y + box.Sin * box.Sin * d1.Z * d1.Z);
        double polar = 2 * box.Slope * d1.X * d1.Y + box.Radius * (d2.Y + box.Sin * box.Cos * d1.Z * d1.Z);
        double azimuthal = 2 * box.Slope * d1.X * box.Sin * d1.Z + box.Radius * (2 * box.Cos * d1.Y * d1.Z + box.Sin * d2.Z);
        return Math.Sqrt(radial * radial + polar * polar + azimuthal * azimuthal);
    }

    /// <summary>1 + max(|x₀ⁱ|, |x₁ⁱ|) for i = 1…3: the controller's per-component error scale over the step.</summary>
    private static Double3 ToleranceScale(Double3 x0, Double3 x1) => Double3.Max(Double3.Abs(x0), Double3.Abs(x1)) + Double3.One;

    /// <summary>Componentwise sup |a(u) − b(u)|: the largest |control point| of the difference curve.</summary>
    private static Double3 MaxAbsDifference(in BernsteinQuartic a, in BernsteinQuartic b) =>
        Double3.Max(Double3.Max(Double3.Max(Double3.Abs(a.P0 - b.P0), Double3.Abs(a.P1 - b.P1)),
            Double3.Max(Double3.Abs(a.P2 - b.P2), Double3.Abs(a.P3 - b.P3))), Double3.Abs(a.P4 - b.P4));

    /// <summary>sup |sin| and sup |cos| over [lo, hi].</summary>
    internal static void SinCosBounds(double lo, double hi, out double sin, out double cos)
    {
        if (!(hi - lo < Math.PI)) { sin = cos = 1; return; }
        ScalarMath.SinCos(lo, out double sl, out double cl);
        ScalarMath.SinCos(hi, out double sh, out double ch);
        sin = Math.Max(Math.Abs(sl), Math.Abs(sh));
        cos = Math.Max(Math.Abs(cl), Math.Abs(ch));
        // Interior extrema: |sin| = 1 at π/2 + kπ, |cos| = 1 at kπ.
        if (Math.PI * Math.Ceiling(lo / Math.PI - 0.5) + 0.5 * Math.PI <= hi) sin = 1;
        if (Math.PI * Math.Ceiling(lo / Math.PI) <= hi) cos = 1;
    }

    /// <summary>Sup bounds of the spherical embedding's factors over a chart box (ρ, ϑ, φ) ∈ [lo, hi].</summary>
    internal readonly struct SphericalBox
    {
        public readonly double Radius, Slope, Bend, Sin, Cos;

        private SphericalBox(double radius, double slope, double bend, double sin, double cos)
        {
            Radius = radius; Slope = slope; Bend = bend; Sin = sin; Cos = cos;
        }

        public static SphericalBox Of<TMetric>(in TMetric metric, Double3 lo, Double3 hi) where TMetric : struct, IMetricField
        {
            metric.SceneRadiusBounds(lo.X, hi.X, out double radius, out double slope, out double bend);
            SinCosBounds(lo.Y, hi.Y, out double sin, out double cos);
            return new SphericalBox(radius, slope, bend, sin, cos);
        }

        /// <summary>sup |DF·v| for a chart displacement with |vⁱ| ≤ v: √((R′v_ρ)² + R²(v_ϑ² + sin²ϑ v_φ²)).</summary>
        public double Stretch(Double3 v) =>
            Math.Sqrt(Slope * Slope * v.X * v.X + Radius * Radius * (v.Y * v.Y + Sin * Sin * v.Z * v.Z));
    }
}
