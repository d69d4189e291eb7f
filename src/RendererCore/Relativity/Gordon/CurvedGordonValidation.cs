using System;
using System.Globalization;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// Set-up checks for media in curved spacetime (<see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/>): the
/// background's chart is Cartesian, and the medium's 4-velocity direction U = ξ_t + v^i ∂_i is timelike over every
/// medium box, so u = U/√(−g(U, U)) exists wherever the metric may need it. Refusals are
/// <see cref="SnapshotBuildException"/>s (the CLI's exit 2) naming the field and the fix. Run
/// <see cref="GordonMedium"/>.From
/// first: it checks |v| &lt; 1 and n.
/// </summary>
/// <remarks>
/// How the check covers a whole box. Kerr–Schild backgrounds (Kerr, Schwarzschild; Minkowski with M = 0) have
/// g = η + f l l with l = (1, l̂), |l̂| = 1 and f = 2Mr³/(r⁴ + a²z²), so g(U, U) = −1 + |v|² + f(1 + l̂·v)² ≤
/// −1 + V² + f(1 + V)² for |v| ≤ V: U is timelike wherever f &lt; κ = (1 − V)/(1 + V). On a box, with r ≥ r_min
/// (Boyer–Lindquist r at the box point nearest the hole in every coordinate: r grows with each |x^i|, its level
/// sets being confocal spheroids) and |z| ≥ Z there, κ(r⁴ + a²z²) − 2Mr³ ≥ p(max(r_min, 3M/2κ)) + κa²Z² with
/// p(r) = κr⁴ − 2Mr³ (p falls until 3M/2κ and rises after), so a positive right side proves f &lt; κ on the whole
/// box. V is an upper bound of |v| over the box (<see cref="VelocityProfile.SpeedBound"/>: exact for uniform,
/// rotating and vortex media; Expression velocities are sampled on 5³ points of each box). A box that fails is
/// split in eight, down to <see cref="MaxSubdivisionDepth"/> levels; a failing box at the last level is refused.
/// At rest (V = 0) the test is f &lt; 1, i.e. g_tt &lt; 0: outside the ergosurface r = M + √(M² − a²cos²θ) (exact
/// on the spin axis, and within the subdivision size elsewhere). Moving media are refused on the bound, which
/// ignores v's direction: some timelike flows (falling inward fast near the hole) are refused too.
/// Expression backgrounds have no such bound: g(U, U) &lt; 0 is tested on <see cref="ExpressionSamplesPerAxis"/>³
/// points of each box at t = 0, a sample, not a proof.
/// </remarks>
public static class CurvedGordonValidation
{
    /// <summary>Levels of eight-way splitting of a box before an uncertified piece is refused (pieces of 1/32 per axis).</summary>
    public const int MaxSubdivisionDepth = 5;

    /// <summary>Samples per axis of a medium box over an Expression background.</summary>
    public const int ExpressionSamplesPerAxis = 17;

    private const int SpeedSamplesPerAxis = 5, WitnessSamplesPerAxis = 33;

    /// <summary>Refuses backgrounds whose chart is not Cartesian, naming the metric and what to use instead.</summary>
    /// <exception cref="SnapshotBuildException">Entity "metric".</exception>
    public static void RequireCartesianChart<TBackground>(in TBackground background) where TBackground : struct, IMetricField
    {
        if (background is CartesianBoyerLindquistKerrMetric)
            throw new SnapshotBuildException("metric", "refractive fields need a metric whose media this renderer certifies: \"KerrBL\" "
                + "(Boyer–Lindquist time with Cartesian axes) is there for chart comparisons; use \"type\": \"Kerr\", the same spacetime "
                + "in Cartesian Kerr–Schild coordinates");
        if (background.Chart == MetricChart.Cartesian) return;
        string what = background switch
        {
            BoyerLindquistKerrMetric => "\"KerrBL\" uses Boyer–Lindquist coordinates (t, r, θ, φ); use \"type\": \"Kerr\", the same spacetime "
                + "in Cartesian Kerr–Schild coordinates",
            SchwarzschildMetric => "Schwarzschild in Schwarzschild coordinates (t, r, θ, φ) is spherical; use \"type\": \"Schwarzschild\" "
                + "(Cartesian Kerr–Schild coordinates)",
            _ when background.Chart == MetricChart.WormholeSpherical =>
                "wormholes (\"Ellis\", \"Interstellar\") have a two-sided spherical chart with no Euclidean placement for a field; "
                + "remove the fields or use Minkowski, Schwarzschild, Kerr or Expression",
            _ => $"{typeof(TBackground).Name} uses the {background.Chart} chart; use Minkowski, Schwarzschild, Kerr or Expression",
        };
        throw new SnapshotBuildException("metric",
            $"refractive fields need a metric on a Cartesian chart (n and the medium velocity live in scene x, y, z): {what}");
    }

    /// <summary>The snapshot's medium boxes (<see cref="CurvedMediaSupport.Of"/>) checked as in the class remarks.</summary>
    /// <exception cref="SnapshotBuildException">A non-Cartesian chart, or a medium box where U may not be timelike.</exception>
    public static void Validate<TBackground>(in TBackground background, SceneSnapshot snapshot, MediumVelocityField velocity,
        Affine3 sceneFromChart) where TBackground : struct, IMetricField =>
        Validate(in background, CurvedMediaSupport.Of(snapshot), velocity, sceneFromChart);

    /// <inheritdoc cref="Validate{TBackground}(in TBackground, SceneSnapshot, MediumVelocityField, Affine3)"/>
    public static void Validate<TBackground>(in TBackground background, CurvedMediaSupport media, MediumVelocityField velocity,
        Affine3 sceneFromChart) where TBackground : struct, IMetricField
    {
        RequireCartesianChart(in background);
        Affine3 chartFromScene = sceneFromChart.Inverse();
        for (int i = 0; i < media.Count; i++)
        {
            Aabb3 box = media.Boxes[i];
            string path = media.Paths[i];
            if (box.IsEmpty) continue;
            if (background is MinkowskiMetric) CheckKerrSchildForm(0, 0, path, box, velocity, in chartFromScene, in background);
            else if (background is KerrSchildMetric ks) CheckKerrSchildForm(ks.Mass, ks.Spin, path, box, velocity, in chartFromScene, in background);
            else CheckSampled(in background, path, box, velocity, in chartFromScene);
        }
    }

    private static void CheckKerrSchildForm<TBackground>(double mass, double spin, string path, Aabb3 box, MediumVelocityField velocity,
        in Affine3 chartFromScene, in TBackground background) where TBackground : struct, IMetricField
    {
        if (!IsFinite(box) && mass > 0)
            throw new SnapshotBuildException(path, "the medium's support is unbounded, so it reaches the hole; give the field a finite support");
        if (!FindUncertified(mass, spin, box, velocity, in chartFromScene, 0, out Aabb3 leaf)) return;

        double top = SpeedBound(velocity, box);
        if (!(top < 1))
            throw new SnapshotBuildException(path, $"medium speed reaches |v| = {F(top)} ≥ c (c = 1); the Gordon metric needs |v| < 1");
        string hole = spin == 0 ? $"the Schwarzschild hole (M = {F(mass)})" : $"the Kerr hole (M = {F(mass)}, a = {F(spin)})";
        // Name a point where U really is not timelike when there is one: in the refused piece, else anywhere in the box.
        bool witnessed = FindWitness(in background, leaf, SpeedSamplesPerAxis, velocity, in chartFromScene, out Double3 p, out double norm)
            || FindWitness(in background, box, WitnessSamplesPerAxis, velocity, in chartFromScene, out p, out norm);
        string where = witnessed ? $"at ({F(p.X)}, {F(p.Y)}, {F(p.Z)})" : $"near ({F(leaf.Center.X)}, {F(leaf.Center.Y)}, {F(leaf.Center.Z)})";
        if (top == 0)
        {
            string region = spin == 0 ? "r ≤ 2M" : "the ergoregion";
            string limit = spin == 0 ? "" : $"; the ergosurface r = M + √(M² − a²cos²θ) reaches 2M at the equator and r₊ = "
                + $"{F(mass + Math.Sqrt(mass * mass - spin * spin))} on the axis";
            throw new SnapshotBuildException(path,
                $"a medium at rest needs a static observer (u = ξ_t/√(−g_tt)), but its support box {Box(box)} reaches into {region} of {hole}, "
                + $"where no static observer exists ({(witnessed ? "g_tt ≥ 0" : "not excluded")} {where}). Move the field so that its support box "
                + $"stays outside {Radius(2 * mass, spin)}{limit}.");
        }
        double safe = 2 * mass * (1 + top) / (1 - top);
        string why = witnessed
            ? $"its 4-velocity direction ξ_t + v^i∂_i is not timelike {where} (g(U, U) = {F(norm)} ≥ 0), so the medium has no 4-velocity there"
            : $"its 4-velocity direction ξ_t + v^i∂_i cannot be shown timelike {where} (the check is the bound |v|² + f(1 + |v|)² < 1 over "
              + "the support box, f = 2Mr³/(r⁴ + a²z²), which ignores the flow's direction), and the metric needs a 4-velocity wherever the medium is";
        throw new SnapshotBuildException(path,
            $"moving at up to |v| = {F(top)} close to {hole}, {why}. Move its support box {Box(box)} "
            + $"beyond {Radius(safe, spin)}, where every speed up to V = {F(top)} is timelike (r = 2M(1 + V)/(1 − V)), or slow the medium down.");
    }

    /// <summary>
    /// A Boyer–Lindquist radius as the user can place it: in Schwarzschild's Kerr–Schild chart it is the Euclidean distance
    /// from the hole; in Kerr's, r ≥ √(ρ² − a²) at Euclidean distance ρ (r² = ½(w + √(w² + 4a²z²)) ≥ w = ρ² − a²), so a
    /// distance ρ ≥ √(r² + a²) suffices.
    /// </summary>
    private static string Radius(double r, double spin) => spin == 0
        ? $"r = {F(r)} (the Euclidean distance from the hole)"
        : $"Boyer–Lindquist r = {F(r)} (a Euclidean distance of √(r² + a²) = {F(Math.Sqrt(r * r + spin * spin))} from the hole is enough)";

    /// <summary>Depth-first search for a piece of the box the bound does not certify; false when every piece is certified.</summary>
    private static bool FindUncertified(double mass, double spin, Aabb3 box, MediumVelocityField velocity, in Affine3 chartFromScene,
        int depth, out Aabb3 leaf)
    {
        leaf = box;
        if (Certified(mass, spin, chartFromScene.TransformBox(in box), SpeedBound(velocity, box))) return false;
        if (depth == MaxSubdivisionDepth || !IsFinite(box)) return true;
        Double3 lo = box.Min, mid = box.Center, hi = box.Max;
        for (int c = 0; c < 8; c++)
        {
            var child = new Aabb3(
                new Double3((c & 1) == 0 ? lo.X : mid.X, (c & 2) == 0 ? lo.Y : mid.Y, (c & 4) == 0 ? lo.Z : mid.Z),
                new Double3((c & 1) == 0 ? mid.X : hi.X, (c & 2) == 0 ? mid.Y : hi.Y, (c & 4) == 0 ? mid.Z : hi.Z));
            if (FindUncertified(mass, spin, child, velocity, in chartFromScene, depth + 1, out leaf)) return true;
        }
        leaf = default;
        return false;
    }

    /// <summary>True when f &lt; (1 − V)/(1 + V) provably holds on the chart box (see the class remarks).</summary>
    internal static bool Certified(double mass, double spin, in Aabb3 chartBox, double speedBound)
    {
        if (!(speedBound < 1)) return false;
        if (mass == 0) return true;
        double kappa = (1 - speedBound) / (1 + speedBound);
        var nearest = new Double3(Nearest(chartBox.Min.X, chartBox.Max.X), Nearest(chartBox.Min.Y, chartBox.Max.Y),
            Nearest(chartBox.Min.Z, chartBox.Max.Z));
        double rMin = new KerrSchildMetric(mass, spin).RadiusAt(nearest.X, nearest.Y, nearest.Z);
        double r = Math.Max(rMin, 1.5 * mass / kappa), z = nearest.Z;
        return kappa * r * r * r * r - 2 * mass * r * r * r + kappa * spin * spin * z * z > 0;
    }

    /// <summary>The point of [lo, hi] nearest 0.</summary>
    private static double Nearest(double lo, double hi) => lo > 0 ? lo : hi < 0 ? hi : 0;

    /// <summary>The sample of the box (samples³ points) where g(U, U) for the actual velocity is largest; true when it is ≥ 0.</summary>
    private static bool FindWitness<TBackground>(in TBackground background, Aabb3 box, int samples, MediumVelocityField velocity,
        in Affine3 chartFromScene, out Double3 at, out double norm) where TBackground : struct, IMetricField
    {
        int m = samples - 1;
        double worst = double.NegativeInfinity;
        at = box.Center;
        for (int i = 0; i <= m; i++)
            for (int j = 0; j <= m; j++)
                for (int k = 0; k <= m; k++)
                {
                    Double3 p = Lerp(box, i, j, k, m);
                    double q = TangentNorm(in background, p, velocity, in chartFromScene);
                    if (!(q <= worst)) { worst = q; at = p; }
                }
        norm = worst;
        return !(worst < 0);
    }

    private static void CheckSampled<TBackground>(in TBackground background, string path, Aabb3 box, MediumVelocityField velocity,
        in Affine3 chartFromScene) where TBackground : struct, IMetricField
    {
        if (!IsFinite(box))
            throw new SnapshotBuildException(path, "the medium's support is unbounded; give the field a finite support");
        const int m = ExpressionSamplesPerAxis - 1;
        for (int i = 0; i <= m; i++)
            for (int j = 0; j <= m; j++)
                for (int k = 0; k <= m; k++)
                {
                    Double3 p = Lerp(box, i, j, k, m);
                    double q = TangentNorm(in background, p, velocity, in chartFromScene);
                    if (q < 0) continue;
                    throw new SnapshotBuildException(path,
                        $"the medium's 4-velocity direction ξ_t + v^i∂_i is not timelike at ({F(p.X)}, {F(p.Y)}, {F(p.Z)}) "
                        + $"(g(U, U) = {F(q)} at t = 0), so it has no 4-velocity there. Move the field (support box {Box(box)}) to where "
                        + $"g_tt + 2g_ti v^i + g_ij v^i v^j < 0, or slow it down (Expression metrics are checked on "
                        + $"{ExpressionSamplesPerAxis}³ points of each support box at t = 0).");
                }
    }

    /// <summary>g(U, U) at scene point p (chart time 0), U = (1, v) with v rotated into the chart; NaN propagates.</summary>
    private static double TangentNorm<TBackground>(in TBackground background, Double3 p, MediumVelocityField velocity, in Affine3 chartFromScene)
        where TBackground : struct, IMetricField
    {
        Double3 q = chartFromScene.TransformPoint(p);
        Double3 v = chartFromScene.TransformVector(velocity.At(p, out _));
        background.Metric(new Vector4d(0, q.X, q.Y, q.Z), out Metric4 g);
        return g.Norm(new Vector4d(1, v.X, v.Y, v.Z));
    }

    /// <summary>An upper bound of |v| over the box: every velocity region overlapping it, bounded on the overlap.</summary>
    internal static double SpeedBound(MediumVelocityField velocity, Aabb3 box)
    {
        double top = 0;
        foreach (VelocityRegion r in velocity.Regions)
        {
            if (!r.Unbounded && !r.Bounds.Overlaps(in box)) continue;
            Aabb3 part = r.Unbounded ? box : new Aabb3(Double3.Max(box.Min, r.Bounds.Min), Double3.Min(box.Max, r.Bounds.Max));
            double s = r.Profile.SpeedBound(in part);
            if (double.IsNaN(s)) s = SampledSpeed(r.Profile, part);
            top = Math.Max(top, s);
        }
        return top;
    }

    private static double SampledSpeed(VelocityProfile profile, Aabb3 box)
    {
        if (!IsFinite(box)) return double.PositiveInfinity;
        const int m = SpeedSamplesPerAxis - 1;
        double top = 0;
        for (int i = 0; i <= m; i++)
            for (int j = 0; j <= m; j++)
                for (int k = 0; k <= m; k++)
                {
                    double s = profile.At(Lerp(box, i, j, k, m), out _).Length();
                    top = double.IsNaN(s) ? double.PositiveInfinity : Math.Max(top, s);
                }
        return top;
    }

    private static Double3 Lerp(in Aabb3 b, int i, int j, int k, int m) => new(
        b.Min.X + (b.Max.X - b.Min.X) * i / m, b.Min.Y + (b.Max.Y - b.Min.Y) * j / m, b.Min.Z + (b.Max.Z - b.Min.Z) * k / m);

    private static bool IsFinite(in Aabb3 b) => b.Min.IsFinite() && b.Max.IsFinite();
    private static string Box(in Aabb3 b) => $"[({F(b.Min.X)}, {F(b.Min.Y)}, {F(b.Min.Z)}) .. ({F(b.Max.X)}, {F(b.Max.Y)}, {F(b.Max.Z)})]";
    private static string F(double v) => v.ToString("G6", CultureInfo.InvariantCulture);
}
