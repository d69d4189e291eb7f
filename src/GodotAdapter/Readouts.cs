using System.Globalization;
using System.Text;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.GodotAdapter;

/// <summary>Text shown by FieldProbe3D and PerfReadout: pure functions of core results, invariant culture.</summary>
public static class Readouts
{
    /// <summary>n, |∇n|, ∇n and the ray acceleration at a probe, plus the contributing fields.</summary>
    public static string Probe(FieldProbeResult r)
    {
        var sb = new StringBuilder();
        sb.Append(CultureInfo.InvariantCulture, $"n = {r.N:F6}\n");
        sb.Append(CultureInfo.InvariantCulture, $"∇n = ({r.Gradient.X:F4}, {r.Gradient.Y:F4}, {r.Gradient.Z:F4})  |∇n| = {r.Gradient.Length():F4}\n");
        sb.Append(CultureInfo.InvariantCulture, $"accel = ({r.Acceleration.X:F4}, {r.Acceleration.Y:F4}, {r.Acceleration.Z:F4})\n");
        sb.Append(CultureInfo.InvariantCulture, $"κmax = {r.CurvatureBound:F4}");
        foreach (FieldContribution c in r.Candidates)
            sb.Append(CultureInfo.InvariantCulture, $"\n  {c.Path} [{c.Model}] δn = {c.DeltaN:F6}");
        return sb.ToString();
    }

    /// <summary>One RenderStep's cost and the frame's progress.</summary>
    public static string Perf(StepReport step, OrchestratorTelemetry t, int passesDone, int passes, int nextRow, int height)
    {
        double progress = passes * height == 0 ? 1 : (passesDone * (double)height + nextRow) / (passes * (double)height);
        return string.Create(CultureInfo.InvariantCulture,
            $"step {step.Milliseconds:F1} ms  rows {step.Rows}  segments {step.Segments}\n" +
            $"frame {100 * System.Math.Min(1, progress):F0}%  pass {System.Math.Min(passesDone + 1, passes)}/{passes}\n" +
            $"bands {t.Bands}  overruns {t.BudgetOverruns}  no-hit {t.NoHitBands}  re-entry refused {t.ReentryRefused}");
    }
}
