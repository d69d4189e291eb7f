using System;
using System.Diagnostics;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Validation.Suites;

/// <summary>Flat space: rays stay straight and vacuum envelopes are exactly zero; curved envelopes contain the true path.</summary>
public sealed class FlatSpaceSuite : IValidationSuite
{
    public string Name => "flat";
    public string Description => "Straight lines in vacuum and conservative envelopes (charter §14.5 flat-space).";

    public SuiteResult Run()
    {
        return new SuiteResult(Name, [StraightLines(), VacuumEnvelopes(), EnvelopeContainsPath()], [], []);
    }

    private ValidationCase StraightLines()
    {
        var clock = Stopwatch.StartNew();
        // A disabled field and a zero-amplitude field: both must leave rays exactly straight.
        var snapshot = ValidationTracer.Snapshot(
            new FieldSourceDesc { Path = "fields/off", Curve = FieldCurveType.Luneburg, Flags = FieldFlags.Disabled },
            new FieldSourceDesc { Path = "fields/zero", Amplitude = 0, ROuter = 2, WorldFromLocal = Affine3.Translation(new Double3(0.5, 0, 0)) });
        double worst = 0;
        long steps = 0;
        ulong state = 11;
        foreach (IntegratorKind kind in new[] { IntegratorKind.Euler, IntegratorKind.RK4, IntegratorKind.DOPRI5, IntegratorKind.Verlet })
            for (int i = 0; i < 50; i++)
            {
                var o = new Double3(Hashing.NextUnit(ref state) - 0.5, Hashing.NextUnit(ref state) - 0.5, -4);
                var d = new Double3(Hashing.NextUnit(ref state) - 0.5, Hashing.NextUnit(ref state) - 0.5, 1).Normalized();
                var (r, chain) = ValidationTracer.Trace(snapshot, ValidationTracer.Settings(kind, 0.05), o, d);
                steps += r.Steps;
                foreach (RaySeg s in chain)
                {
                    Double3 v = s.B - o;
                    worst = Math.Max(worst, (v - d * Double3.Dot(v, d)).Length() / Math.Max(1, v.Length()));
                }
                worst = Math.Max(worst, (r.Final.Direction - d).Length());
            }
        return new ValidationCase(Name, "straight-lines", "distance of every segment end from the initial line, relative to distance travelled",
            "closed form: n ≡ 1 ⇒ straight line", 1e-12, worst, steps, clock.Elapsed.TotalMilliseconds,
            "200 rays (Euler, RK4, DOPRI5, Verlet) through a disabled field and a zero-amplitude field");
    }

    private ValidationCase VacuumEnvelopes()
    {
        var clock = Stopwatch.StartNew();
        var snapshot = ValidationTracer.Snapshot(new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg });
        double worst = 0;
        long steps = 0;
        for (int i = 0; i < 40; i++)
        {
            // Rays that miss the lens's support box fly in vacuum: the chord is the path, so the bound must be 0.
            var o = new Double3(-3 + 0.15 * i, 1.5, -5);
            var (r, chain) = ValidationTracer.Trace(snapshot, ValidationTracer.Settings(IntegratorKind.RK4, 0.05), o, Double3.UnitZ);
            steps += r.Steps;
            foreach (RaySeg s in chain) worst = Math.Max(worst, s.RadiusBound);
        }
        return new ValidationCase(Name, "vacuum-envelope-zero", "largest RadiusBound of a segment outside every field",
            "closed form: vacuum segments are exact chords", 0, worst, steps, clock.Elapsed.TotalMilliseconds, "40 rays passing the Luneburg lens's support box");
    }

    private ValidationCase EnvelopeContainsPath()
    {
        var clock = Stopwatch.StartNew();
        var snapshot = ValidationTracer.Snapshot(new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg });
        double worst = 0;
        long steps = 0;
        for (int i = 0; i < 12; i++)
        {
            var o = new Double3(-0.9 + 0.15 * i, 0.1, -3);
            var coarse = ValidationTracer.Trace(snapshot, new TransportSettings(IntegratorKind.RK4, 1e-10, 0.05, 1e-4, 0.5, 0, 1, 4, 100000, 10), o, Double3.UnitZ);
            // The reference path: the same ray at a 50× finer step, one segment per step (its ends are dense path samples).
            var fine = ValidationTracer.Trace(snapshot, ValidationTracer.Settings(IntegratorKind.RK4, 0.001, escapeRadius: 10), o, Double3.UnitZ);
            steps += coarse.Result.Steps + fine.Result.Steps;
            double s0 = 0;
            int k = 0;
            foreach (RaySeg seg in coarse.Chain)
            {
                while (k < fine.Chain.Count && fine.Chain[k].TraveledB <= seg.TraveledB)
                {
                    if (fine.Chain[k].TraveledB > s0)
                    {
                        double dist = DistanceToSegment(fine.Chain[k].B, seg.A, seg.B);
                        // 1e-7 covers the coarse path's own global error against the fine one (RK4 at h = 0.05 over ~2 units).
                        worst = Math.Max(worst, dist / (seg.RadiusBound + 1e-7));
                    }
                    k++;
                }
                s0 = seg.TraveledB;
            }
        }
        return new ValidationCase(Name, "envelope-contains-path", "largest (distance of the fine path from its coarse segment's chord) / (RadiusBound + 1e-7)",
            "bound K·L²/8 (curvature K, arc length L); reference path at 50× finer steps", 1, worst, steps, clock.Elapsed.TotalMilliseconds,
            "12 rays through a Luneburg lens, RK4 h = 0.05, a segment every 4 steps");
    }

    internal static double DistanceToSegment(Double3 p, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double len2 = ab.LengthSquared();
        double t = len2 > 0 ? Math.Clamp(Double3.Dot(p - a, ab) / len2, 0, 1) : 0;
        return (a + ab * t - p).Length();
    }
}
