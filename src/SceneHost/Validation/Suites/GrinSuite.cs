using System;
using System.Collections.Generic;
using System.Diagnostics;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Validation.Suites;

/// <summary>GRIN media with known ray families: Luneburg, Maxwell fish-eye, linear slab (charter §14.5 GRIN).</summary>
public sealed class GrinSuite : IValidationSuite
{
    public string Name => "grin";
    public string Description => "Known GRIN profiles: Luneburg focus, Maxwell fish-eye imaging, the slab invariant n·cos θ.";

    public SuiteResult Run() => new(Name, [Luneburg(), FishEye(), Slab()], [], [Image("luneburg", FieldCurveType.Luneburg), Image("fisheye", FieldCurveType.MaxwellFishEye)]);

    private ValidationCase Luneburg()
    {
        var clock = Stopwatch.StartNew();
        var snapshot = ValidationTracer.Snapshot(new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 1 });
        double worst = 0;
        long steps = 0;
        foreach (var (hx, hy) in new[] { (0.0, 0.2), (0.0, 0.5), (0.0, 0.8), (0.3, 0.3), (-0.6, 0.1), (0.0, -0.7), (0.45, -0.45), (0.9, 0.0) })
        {
            var (r, chain) = ValidationTracer.Trace(snapshot, new TransportSettings(IntegratorKind.DOPRI5, 1e-11, 0.01, 1e-8, 0.01, 0, 1, 1, 1_000_000, 10),
                new Double3(hx, hy, -3), Double3.UnitZ);
            steps += r.Steps;
            worst = Math.Max(worst, (ExitPoint(chain, 1) - new Double3(0, 0, 1)).Length());
        }
        return new ValidationCase(Name, "luneburg-focus", "distance of each ray's exit point from the antipode (0, 0, R), in units of R",
            "Luneburg 1944: n = √(2 − (r/R)²) focuses a collimated beam on the far surface", 1e-6, worst, steps, clock.Elapsed.TotalMilliseconds,
            "8 collimated rays, DOPRI5 tol 1e-11, max step 0.01 R");
    }

    /// <summary>Where the polyline crosses |x| = R going out (linear interpolation between the two straddling points).</summary>
    private static Double3 ExitPoint(List<RaySeg> chain, double radius)
    {
        for (int i = 0; i < chain.Count; i++)
        {
            double ra = chain[i].A.Length(), rb = chain[i].B.Length();
            if (ra < radius && rb >= radius)
                return Double3.Lerp(chain[i].A, chain[i].B, (radius - ra) / (rb - ra));
        }
        return new Double3(double.NaN, double.NaN, double.NaN);
    }

    private ValidationCase FishEye()
    {
        var clock = Stopwatch.StartNew();
        const double R = 1;
        var snapshot = ValidationTracer.Snapshot(new FieldSourceDesc { Path = "fields/eye", Curve = FieldCurveType.MaxwellFishEye, Amplitude = 2, ROuter = 6, ProfileRadius = R });
        var p = new Double3(0.5, 0.2, 0);
        Double3 image = p * (-R * R / p.LengthSquared());
        double worst = 0;
        long steps = 0;
        int used = 0;
        for (int i = 0; i < 40 && used < 10; i++)
        {
            double a = 0.3 + 0.37 * i;
            var d = new Double3(Math.Cos(a), Math.Sin(a), 0.2 * Math.Sin(3 * a)).Normalized();
            // Keep rays whose circle (radius ρ = (|P|² + R²)/(2|P·m|), m ⟂ d in the ray's plane through the centre)
            // stays well inside the support (|x| ≤ |c| + ρ < 6) and reaches P′ within the 20-unit path limit.
            var m = Double3.Cross(Double3.Cross(p, d).Normalized(), d);
            double rho = (p.LengthSquared() + R * R) / (2 * Math.Abs(Double3.Dot(p, m)));
            if (!(rho <= 2.5)) continue;
            used++;
            var (r, chain) = ValidationTracer.Trace(snapshot, new TransportSettings(IntegratorKind.DOPRI5, 1e-11, 0.001, 1e-8, 0.001, 0, 1, 1, 2_000_000, 50),
                p, d, stopAfter: 20);
            steps += r.Steps;
            double closest = double.PositiveInfinity;
            foreach (RaySeg s in chain) closest = Math.Min(closest, FlatSpaceSuite.DistanceToSegment(image, s.A, s.B));
            worst = Math.Max(worst, closest / R);
        }
        return new ValidationCase(Name, "fisheye-imaging", "closest approach of each ray from P to P′ = −R²P/|P|², in units of R",
            "Maxwell 1854: n = n₀/(1 + (r/R)²) images every point P onto P′", 1e-6, worst, steps, clock.Elapsed.TotalMilliseconds,
            "10 rays from P = (0.5, 0.2, 0) whose circles stay inside the support, n₀ = 2, DOPRI5 tol 1e-11, max step 1e-3 R (chord sagitta ≤ 1.3e-7 R)");
    }

    private ValidationCase Slab()
    {
        var clock = Stopwatch.StartNew();
        // SlabY with the Linear curve: n = 1 + amplitude·(a + b·u), u = (y + rOuter)/(2 rOuter).
        var snapshot = ValidationTracer.Snapshot(new FieldSourceDesc
        {
            Path = "fields/slab", Shape = FieldShapeType.BoxVolume, Flags = FieldFlags.SlabY, Curve = FieldCurveType.Linear,
            A = 0.25, B = 1, Amplitude = 0.5, ROuter = 4,
        });
        var d0 = new Double3(1, 0.35, 0.2).Normalized();
        var (r, chain) = ValidationTracer.Trace(snapshot, new TransportSettings(IntegratorKind.DOPRI5, 1e-12, 0.01, 1e-8, 0.05, 0, 1, 1, 1_000_000, 50),
            new Double3(-3, -1, 0), d0, stopAfter: 5);
        FieldSystem field = snapshot.FieldSystem;
        double invariant0 = double.NaN, worst = 0;
        for (int i = 1; i < chain.Count; i++)
        {
            // The horizontal part of the unit tangent, from the chord of consecutive short segments, times n at the midpoint.
            Double3 t = (chain[i].B - chain[i].A).Normalized();
            Double3 mid = (chain[i].A + chain[i].B) * 0.5;
            if (!snapshot.Fields.WorldBounds[0].Contains(mid)) continue;
            double inv = field.IndexAt(mid, out _) * Math.Sqrt(t.X * t.X + t.Z * t.Z);
            if (double.IsNaN(invariant0)) invariant0 = inv; else worst = Math.Max(worst, Math.Abs(inv - invariant0) / invariant0);
        }
        return new ValidationCase(Name, "slab-invariant", "relative drift of n·cos θ (θ the angle to the slab planes) along the ray",
            "conserved quantity: ∂n/∂x = ∂n/∂z = 0 ⇒ n·t_horizontal constant", 1e-6, worst, r.Steps, clock.Elapsed.TotalMilliseconds,
            "DOPRI5 tol 1e-12; tangent from 0.01-long chords (chord-vs-tangent error O(κ²h²) ≈ 1e-7 bounds the tolerance)");
    }

    private static ValidationImage Image(string name, FieldCurveType profile)
    {
        var scene = new SceneDescription
        {
            Name = name,
            Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0, 0.9, 4)), Width = 160, Height = 90, FovYDegrees = 45 },
            Fields = [new FieldSourceDesc { Path = "fields/lens", Curve = profile, Amplitude = 2, ROuter = 0.8, ProfileRadius = 0.8, WorldFromLocal = Affine3.Translation(new Double3(0, 0.9, 1)) }],
            Primitives =
            [
                new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 1 },
                new PrimitiveDesc { Path = "objects/wall", Kind = PrimitiveKind.Box, MaterialIndex = 1, WorldFromLocal = Affine3.FromTrs(new Double3(0, 1.5, -2), default, new Double3(6, 3, 0.2)) },
            ],
            Materials = [new MaterialDesc(), new MaterialDesc { Name = "checker", CheckerColor = new Double3(0.1, 0.15, 0.4), CheckerScale = 0.25 }],
            Render = new RenderSettingsDesc { StepLength = 0.03 },
        };
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 1 }, new RenderStats());
        byte[] rgb = ToneMapper.Map(film.Radiance, new ToneMapSettings(1, ToneCurve.AcesFitted), out _);
        return new ValidationImage(name, $"{profile} lens (RK4, step 0.03) in front of a checkered wall", PngEncoder.Encode(rgb, film.Width, film.Height, 3));
    }
}
