using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// A scene's moving media, checked for the Gordon transport: the medium speed stays below c (|v| &lt; 1) and
/// n ≥ 1 inside every field that does not opt in (<see cref="FieldSourceDesc.AllowSubluminalIndex"/>);
/// n ≤ 0 is always refused. Build once per frame.
/// </summary>
public sealed class GordonMedium
{
    /// <summary>Samples per axis over a field's bounds where no exact bound is known.</summary>
    public const int SamplesPerAxis = 9;

    private GordonMedium(MediumVelocityField velocity) { Velocity = velocity; }

    public MediumVelocityField Velocity { get; }

    /// <summary>The velocities of <paramref name="scene"/>'s fields, validated against the snapshot's index.</summary>
    /// <exception cref="SnapshotBuildException">A medium reaches |v| ≥ 1, or n &lt; 1 without the opt-in, or n ≤ 0.</exception>
    public static GordonMedium From(SceneDescription scene, SceneSnapshot snapshot) => From(scene.Fields, snapshot.FieldSystem);

    /// <inheritdoc cref="From(SceneDescription, SceneSnapshot)"/>
    public static GordonMedium From<TIndex>(IReadOnlyList<FieldSourceDesc> fields, TIndex index) where TIndex : struct, IRefractiveIndexField
    {
        FieldSourceDesc[] ordered = fields.Where(f => (f.Flags & FieldFlags.Disabled) == 0)
            .OrderBy(f => f.Path, StringComparer.Ordinal).ToArray();
        foreach (FieldSourceDesc f in ordered)
        {
            var region = new VelocityRegion(default, f.WorldFromLocal, f.Shape, f.ROuter);
            CheckIndex(f, in region, index);
            if (f.Velocity is not null)
                CheckSpeed(f.Path, new VelocityRegion(VelocityProfile.From(f.Velocity, f.WorldFromLocal.T), f.WorldFromLocal, f.Shape, f.ROuter));
        }
        return new GordonMedium(MediumVelocityField.FromFields(ordered));
    }

    /// <summary>
    /// The Gordon tier integrates the fields' optical metric as a smooth metric: it has no interfaces, so where n jumps
    /// (a field whose δn is not 0 at its support's edge) it would cross without refracting. A jump larger than
    /// <paramref name="tolerance"/> (the run's local error tolerance: a jump of δ turns a ray by about δ·tan θ, below
    /// what one step may err by) is refused, naming the field; the GRIN transport refracts there (docs/GEOMETRY.md "Index jumps").
    /// </summary>
    /// <exception cref="SnapshotBuildException">An enabled field jumps by more than the tolerance at its edge.</exception>
    public static void RefuseIndexJumps(FieldEntitySOA fields, FieldSystem index, double tolerance)
    {
        for (int i = 0; i < fields.Count; i++)
        {
            if ((fields.Flags[i] & FieldFlags.Disabled) != 0) continue;
            double jump = index.EdgeJump(i);
            if (!(jump > tolerance)) continue;
            throw new SnapshotBuildException(fields.Paths[i], $"n jumps by {F(jump)} across this field's boundary (its δn at rOuter), more than the "
                + $"tolerance {F(tolerance)}, and the Gordon transport model integrates the optical metric with no interfaces, so it cannot refract there; "
                + "give the field a profile that reaches 0 at its edge (e.g. a Power curve, or a Luneburg lens with profileRadius = rOuter), "
                + "or render with transportModel \"Grin\", which refracts at the jump.");
        }
    }

    /// <summary>Media at rest (the snapshot carries no velocities): only n is checked, and n &lt; 1 is refused.</summary>
    public static GordonMedium AtRest(SceneSnapshot snapshot)
    {
        FieldEntitySOA f = snapshot.Fields;
        FieldSystem index = snapshot.FieldSystem;
        for (int i = 0; i < f.Count; i++)
        {
            if ((f.Flags[i] & FieldFlags.Disabled) != 0) continue;
            Sample(f.WorldBounds[i], p =>
            {
                double n = index.IndexAt(p, out _);
                if (!(n >= 1)) throw IndexRefusal(f.Paths[i], n, p, canOptIn: false);
            });
        }
        return new GordonMedium(MediumVelocityField.AtRest);
    }

    /// <summary>Checks a velocity region: exact bounds where known, else the sample grid over its support.</summary>
    /// <exception cref="SnapshotBuildException">|v| ≥ 1 somewhere.</exception>
    public static void CheckSpeed(string path, VelocityRegion region)
    {
        double bound = region.Profile.SpeedBound(region.Bounds);
        if (double.IsFinite(bound))
        {
            if (bound >= 1)
                throw new SnapshotBuildException(path, $"medium speed reaches |v| = {F(bound)} ≥ c (c = 1); the Gordon metric needs |v| < 1 everywhere");
            return;
        }
        Sample(region.Bounds, p =>
        {
            if (!region.Contains(p)) return;
            double s = region.Profile.At(p, out _).Length();
            if (!(s < 1))
                throw new SnapshotBuildException(path, $"medium speed |v| = {F(s)} ≥ c (c = 1) at ({F(p.X)}, {F(p.Y)}, {F(p.Z)}); the Gordon metric needs |v| < 1 everywhere");
        });
    }

    private static void CheckIndex<TIndex>(FieldSourceDesc f, in VelocityRegion support, TIndex index) where TIndex : struct, IRefractiveIndexField
    {
        VelocityRegion s = support;
        Sample(s.Bounds, p =>
        {
            if (!s.Contains(p)) return;
            double n = index.IndexAt(p, out _);
            if (!(n > 0) || (n < 1 && !f.AllowSubluminalIndex)) throw IndexRefusal(f.Path, n, p, canOptIn: n > 0);
        });
    }

    private static SnapshotBuildException IndexRefusal(string path, double n, Double3 p, bool canOptIn) =>
        new(path, $"refractive index n = {F(n)} at ({F(p.X)}, {F(p.Y)}, {F(p.Z)}): the Gordon transport needs n ≥ 1"
            + (canOptIn ? "; set \"allowSubluminalIndex\": true on the field to accept n < 1 (phase velocity above c)" : " (and n > 0 always)"));

    private static void Sample(in Aabb3 box, Action<Double3> visit)
    {
        if (box.IsEmpty || !double.IsFinite(box.Min.X + box.Max.X + box.Min.Y + box.Max.Y + box.Min.Z + box.Max.Z)) return;
        int m = SamplesPerAxis - 1;
        for (int i = 0; i <= m; i++)
            for (int j = 0; j <= m; j++)
                for (int k = 0; k <= m; k++)
                    visit(new Double3(Lerp(box.Min.X, box.Max.X, i, m), Lerp(box.Min.Y, box.Max.Y, j, m), Lerp(box.Min.Z, box.Max.Z, k, m)));
    }

    private static double Lerp(double a, double b, int i, int m) => a + (b - a) * i / m;
    private static string F(double v) => v.ToString("G6", CultureInfo.InvariantCulture);
}
