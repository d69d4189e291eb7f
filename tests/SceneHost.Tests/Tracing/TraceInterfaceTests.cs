using System;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Optics;
using XPrimeRay.SceneHost.Tracing;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Tracing;

/// <summary>trace reports each index jump with the two branch weights, which must be Fresnel's R and T = 1 − R.</summary>
public class TraceInterfaceTests
{
    [Fact]
    public void SlabEventsCarryTheFresnelWeightsOfBothBranches()
    {
        string path = Path.Combine(Path.GetTempPath(), $"xprimeray-trace-slab-{Environment.ProcessId}.json");
        File.WriteAllText(path, """
            { "format": "xprimeray-scene/1",
              "fields": [ { "name": "slab", "shape": "BoxVolume", "curve": "Linear", "a": 1, "b": 0, "amplitude": 0.5, "rOuter": 1,
                            "transform": { "scale": [10, 10, 0.5] } } ] }
            """);
        try
        {
            double ti = 30 * Math.PI / 180;
            TraceReport r = SingleRayTracer.Trace(new TraceRequest { ScenePath = path, From = new Double3(0, 0, -3), Direction = new Double3(Math.Sin(ti), 0, Math.Cos(ti)) });
            Assert.Equal(2, r.Interfaces.Count);
            Assert.All(r.Interfaces, e => Assert.Equal(InterfaceEvent.Refract, e.Event));
            // Closed form at the entry face (the exit face has the same R by reciprocity).
            double tt = Math.Asin(Math.Sin(ti) / 1.5);
            double rs = Math.Sin(ti - tt) / Math.Sin(ti + tt), rp = Math.Tan(ti - tt) / Math.Tan(ti + tt);
            double reflectance = 0.5 * (rs * rs + rp * rp);
            foreach (var e in r.Interfaces)
            {
                // Derived from the losses before and after the event: exact up to rounding of 1 − loss (1e-15).
                Assert.Equal(reflectance, e.OtherBranchWeight, 12);
                Assert.Equal(1, e.FollowedWeight + e.OtherBranchWeight, 14);
                Assert.Equal(0.5, Math.Abs(e.Position.Z), 9);
            }
            Assert.Equal(new[] { -0.5, 0.5 }, r.Interfaces.Select(e => Math.Round(e.Position.Z, 9)).ToArray());
        }
        finally { File.Delete(path); }
    }

    [Fact]
    public void TraceFollowsTheRefractedRayThroughADielectricBallToItsParaxialFocus()
    {
        // A glass ball of diameter D = 2 and n = 1.5 as a dielectric sphere: the refracted ray crosses the axis at the
        // paraxial focal length f = nD/(4(n − 1)) = 1.5 from the centre, shifted by spherical aberration O(h²).
        string path = Path.Combine(Path.GetTempPath(), $"xprimeray-trace-ball-{Environment.ProcessId}.json");
        File.WriteAllText(path, """
            { "format": "xprimeray-scene/1",
              "materials": { "glass": { "type": "dielectric", "ior": 1.5 } },
              "objects": [ { "type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "glass" } ] }
            """);
        try
        {
            foreach (double h in new[] { 1e-3, 2e-3 })
            {
                TraceReport r = SingleRayTracer.Trace(new TraceRequest { ScenePath = path, From = new Double3(h, 0, -3), Direction = new Double3(0, 0, 1) });
                Assert.Equal(2, r.Interfaces.Count);
                Assert.All(r.Interfaces, e => Assert.Equal(InterfaceEvent.Refract, e.Event));
                Double3 p = r.Transport.Final.Position, d = r.Transport.Final.Direction;
                double zFocus = p.Z - p.X / d.X * d.Z;
                // Same aberration as the field ball (BallLensFieldTests): −4.2e-7 at h = 1e-3; the spawn offset 1e-7 adds less.
                Assert.True(Math.Abs(zFocus - 1.5) < 10 * h * h, $"h = {h}: focus at {zFocus:F9}");
                // Normal-ish incidence: R ≈ 0.04 at each surface, and the followed weight is the product of both T.
                Assert.Equal(r.Interfaces[0].FollowedWeight * r.Interfaces[1].FollowedWeight, 1 - r.Transport.InterfaceLoss, 12);
                Assert.Equal(0.04, r.Interfaces[0].OtherBranchWeight, 5);
            }
        }
        finally { File.Delete(path); }
    }
}
