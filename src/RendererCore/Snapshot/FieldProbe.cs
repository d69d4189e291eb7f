using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>One field's share of the index at a probed point.</summary>
public readonly record struct FieldContribution(int FieldIndex, string Path, MetricModel Model, double DeltaN, Double3 Gradient);

/// <summary>
/// What the fields are doing at one point (charter §12 FieldProbe3D, as a library call). Acceleration is the
/// ray equation's (∇n − (∇n·t)t)/n for the probed direction t, or ∇n/n when none was given.
/// </summary>
public sealed record FieldProbeResult(
    Double3 Position,
    double N,
    Double3 Gradient,
    Double3 Acceleration,
    double CurvatureBound,
    IReadOnlyList<FieldContribution> Candidates);

/// <summary>Evaluates n, ∇n and each candidate field's contribution at a point.</summary>
public static class FieldProbe
{
    public static FieldProbeResult At(SceneSnapshot snapshot, Double3 p, Double3? direction = null)
    {
        FieldSystem fields = snapshot.FieldSystem;
        double n = fields.IndexAt(p, out Double3 g);
        var list = new List<FieldContribution>();
        for (int i = 0; i < snapshot.Fields.Count; i++)
        {
            if (!snapshot.Fields.WorldBounds[i].Contains(p)) continue;
            double dn = fields.Contribution(i, p, out Double3 gi);
            list.Add(new FieldContribution(i, snapshot.Fields.Paths[i], snapshot.Fields.Model[i], dn, gi));
        }
        Double3 accel = direction is { } d ? fields.AccelAt(p, d.Normalized()) : g / n;
        return new FieldProbeResult(p, n, g, accel, snapshot.CurvatureGrid.MaxCurvatureAt(p), list);
    }
}
