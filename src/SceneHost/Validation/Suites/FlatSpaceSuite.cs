using System;
using System.Diagnostics;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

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
        FieldSystem field = snapshot.FieldSystem;
        var system = new GrinRaySystem<FieldSystem>(field);
        const double h = 0.05;
        const int stepsPerSegment = 4, refine = 100;
        double worst = 0;
        long steps = 0;
        int segments = 0;
        for (int i = 0; i < 12; i++)
        {
            var start = new Double3(-0.8 + 0.14 * i, 0.1, -0.5);
            double n0 = field.IndexAt(start, out _);
            var y = new GrinState(start, new Double3(0.1, 0, 1).Normalized() * n0, 0);
            var coarse = new RungeKutta4<GrinState>();
            while (y.X.Length() < 0.95)
            {
                // One segment of the transport's kind: CollisionEveryNSteps RK4 steps, bound from EnvelopeBound.
                GrinState segmentStart = y;
                double k = Curvature(field, y.X);
                for (int j = 0; j < stepsPerSegment; j++)
                {
                    y = coarse.Step(ref system, in y, h / y.P.Length(), 0, 0, out _);
                    k = Math.Max(k, Curvature(field, y.X));
                }
                double length = y.S - segmentStart.S;
                double bound = EnvelopeBound.Radius(segmentStart.X, y.X, length, k, snapshot.CurvatureGrid);
                // The true path between A and B: the same start state re-integrated with 100× smaller steps.
                var fine = new RungeKutta4<GrinState>();
                GrinState z = segmentStart;
                double deviation = 0;
                for (int j = 0; j < stepsPerSegment * refine; j++)
                {
                    z = fine.Step(ref system, in z, h / refine / z.P.Length(), 0, 0, out _);
                    deviation = Math.Max(deviation, DistanceToSegment(z.X, segmentStart.X, y.X));
                }
                // The coarse end itself is off the true path by the method's local error; that gap is not the envelope's.
                double endGap = (z.X - y.X).Length();
                worst = Math.Max(worst, Math.Max(0, deviation - endGap) / bound);
                steps += stepsPerSegment * (1 + refine);
                segments++;
            }
        }
        return new ValidationCase(Name, "envelope-contains-path", "largest (deviation of the true path from the chord − end gap) / RadiusBound",
            "bound K·L²/8 for curvature ≤ K over arc length L; true path = 100× finer re-integration from the segment's start state",
            1, worst, steps, clock.Elapsed.TotalMilliseconds, $"{segments} RK4 segments (h = 0.05, 4 steps each) inside a Luneburg lens");
    }

    private static double Curvature(FieldSystem field, Double3 p)
    {
        double n = field.IndexAt(p, out Double3 g);
        return g.Length() / n;
    }

    internal static double DistanceToSegment(Double3 p, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double len2 = ab.LengthSquared();
        double t = len2 > 0 ? Math.Clamp(Double3.Dot(p - a, ab) / len2, 0, 1) : 0;
        return (a + ab * t - p).Length();
    }
}
