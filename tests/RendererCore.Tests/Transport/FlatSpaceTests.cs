using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Transport;

/// <summary>
/// Where n ≡ 1 the ray equation has the straight line as its exact solution, so any transport output
/// other than a straight line is an error of the transport itself.
/// </summary>
public class FlatSpaceTests
{
    // Tolerance: every operation on a straight ray is a few roundings of O(|x|) numbers per step (x + h·p
    // with p exactly constant because ∇n is exactly 0); over ≤ a few hundred steps that accumulates to far
    // below 1e-12 of the travelled distance. A single spurious bend of the smallest meaningful size
    // (1e-9 rad) would be caught.
    private const double RelTol = 1e-12;

    public static IEnumerable<object[]> Scenes()
    {
        // No fields at all.
        yield return ["empty", Array.Empty<FieldSourceDesc>()];
        // A strong lens that is disabled must not bend anything.
        yield return ["disabled", new[]
        {
            new FieldSourceDesc { Path = "lens", Curve = FieldCurveType.Luneburg, ROuter = 1, Flags = FieldFlags.Disabled },
        }];
        // A field with zero amplitude: the ray is integrated step by step through the box but δn = 0.
        yield return ["zero-amplitude", new[]
        {
            new FieldSourceDesc { Path = "flat", Curve = FieldCurveType.Polynomial, A = 1, B = 2, C = -3, Amplitude = 0, ROuter = 1.5 },
        }];
        // A Luneburg lens whose box the ray crosses only through a corner, outside the ball: δn = 0 there.
        yield return ["box-corner", new[]
        {
            new FieldSourceDesc { Path = "lens", Curve = FieldCurveType.Luneburg, ROuter = 1 },
        }];
    }

    [Theory]
    [MemberData(nameof(Scenes))]
    public void RaysStayStraight(string name, FieldSourceDesc[] fields)
    {
        SceneSnapshot snapshot = TransportHarness.Snapshot(fields);
        // Along an edge region of [-1,1]³ (|y|, |z| ≈ 0.8): inside the box, but ≥ 1.1 from the centre, outside the ball.
        var origin = new Double3(-1.5, 0.8, 0.75);
        Double3 dir = (new Double3(1.5, 0.85, 0.8) - origin).Normalized();
        Assert.True(name != "box-corner" || ClosestApproachToOrigin(origin, dir) > 1.05, "ray must miss the ball");

        foreach (IntegratorKind kind in new[] { IntegratorKind.Euler, IntegratorKind.RK4, IntegratorKind.DOPRI5, IntegratorKind.Verlet })
        {
            var settings = TransportHarness.Settings(kind, 0.05, tolerance: 1e-8, collisionEvery: 2);
            var (result, segments) = TransportHarness.Trace(snapshot, settings, origin, dir);

            Assert.Equal(TerminationCode.Escaped, result.Termination);
            Assert.NotEmpty(segments);
            double travelled = (result.Final.Position - origin).Length();
            Assert.True((result.Final.Direction - dir).Length() <= RelTol, $"{name}/{kind}: direction changed by {(result.Final.Direction - dir).Length():E2}");
            Assert.True(Math.Abs(result.Final.PathLength - travelled) <= RelTol * travelled,
                $"{name}/{kind}: path length {result.Final.PathLength:R} vs distance {travelled:R}");
            Double3 previous = origin;
            foreach (RaySeg s in segments)
            {
                Assert.Equal(previous, s.A); // chains are contiguous
                double off = TransportHarness.DistanceToLine(s.B, origin, dir);
                Assert.True(off <= RelTol * (1 + (s.B - origin).Length()), $"{name}/{kind}: endpoint off the line by {off:E2}");
                Assert.True(Math.Abs(s.TraveledB - (s.B - origin).Length()) <= RelTol * (1 + s.TraveledB), $"{name}/{kind}: traveled mismatch");
                previous = s.B;
            }
            if (name is "empty" or "disabled") Assert.Single(segments); // exact vacuum flight: one segment
            else Assert.True(result.Steps >= 3 && segments.Count >= 2, "the ray must have been integrated through the field box");
        }
    }

    private static double ClosestApproachToOrigin(Double3 o, Double3 d) => TransportHarness.DistanceToLine(default, o, d);
}
