using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Film.Relativistic;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Shading;

/// <summary>
/// Turns the kernels' ray outcomes into film samples on the host, with the CPU's own shading classes: the disk through
/// <see cref="RelativisticShading"/> with its g, the sky of the ray's universe (<see cref="Background"/>) shifted by g,
/// black for a horizon, a numerical failure or a stopped ray; AOVs for sample 0 and the statistics counters, as the CPU band
/// renderer writes them for a ray that hit no geometry.
/// </summary>
public sealed class EndShading
{
    private readonly FilmBuffer _film;
    private readonly Background _sky, _farSky;
    private readonly RelativisticShading _shading;
    private readonly Double3 _diskAxis;

    public EndShading(SceneSnapshot snapshot, FilmBuffer film)
    {
        _film = film;
        _sky = new Background(snapshot.Background);
        _farSky = snapshot.Metric?.FarBackground is { } far ? new Background(far) : _sky;
        _shading = new RelativisticShading(snapshot.Metric?.Disk, snapshot.Metric?.Redshift ?? false, snapshot.Metric?.Placement ?? Affine3.Identity);
        _diskAxis = snapshot.Metric is { } m ? m.Placement.TransformVector(Double3.UnitZ) : Double3.UnitZ;
    }

    /// <summary>Adds sample <paramref name="sample"/> of <paramref name="pixel"/>; samples of a pixel must come in sample order.</summary>
    public void Add(int pixel, int sample, in TransportResult r, ref RowCounters c)
    {
        _film.AddSample(pixel, Radiance(in r, ref c));
        c.Rays++;
        c.Steps += r.Steps;
        c.Segments += r.Segments;
        c.RejectedSteps += r.RejectedSteps;
        c.MaxConstraintDrift = Math.Max(c.MaxConstraintDrift, r.MaxConstraintDrift);
        c.MaxSegmentsPerRay = Math.Max(c.MaxSegmentsPerRay, r.Segments);
        if (sample == 0) WriteAovs(pixel, in r);
    }

    /// <summary>The means of the first <paramref name="rows"/> rows (all their samples added), and the film marked done that far.</summary>
    public void Resolve(int rows)
    {
        for (int y = 0; y < rows; y++) _film.ResolveRow(y);
        _film.RowsDone = rows;
    }

    private Double3 Radiance(in TransportResult r, ref RowCounters c)
    {
        if (r.HitDisk) { c.Hits++; return _shading.DiskRadiance(in r); }
        switch (r.Termination)
        {
            case TerminationCode.Escaped:
                c.Escaped++;
                return _shading.Sky((r.Universe == 0 ? _sky : _farSky).Radiance(r.Final.Direction), r.FrequencyRatio);
            case TerminationCode.MaxSteps: c.MaxSteps++; return default;
            case TerminationCode.NumericalFailure: c.Failures++; return default;
            default: return default; // a horizon, or a ray stopped at the segment cap: no light
        }
    }

    private void WriteAovs(int pixel, in TransportResult r)
    {
        _film.Termination[pixel] = (byte)(r.HitDisk ? TerminationCode.Hit : r.Termination);
        _film.StepCount[pixel] = r.Steps;
        _film.Universe[pixel] = (byte)r.Universe;
        _film.FrequencyRatio[pixel] = r.HitDisk || r.Termination == TerminationCode.Escaped
            ? (r.FrequencyRatio == 0 ? 1f : (float)r.FrequencyRatio) : float.NaN;
        if (!r.HitDisk) return;
        _film.HitDistance[pixel] = (float)r.Final.PathLength;
        Double3 n = Double3.Dot(_diskAxis, r.Final.Direction) > 0 ? -_diskAxis : _diskAxis;
        _film.Normal[pixel * 3] = (float)n.X; _film.Normal[pixel * 3 + 1] = (float)n.Y; _film.Normal[pixel * 3 + 2] = (float)n.Z;
    }
}
