using System.Collections.Generic;
using System.Threading;

namespace XPrimeRay.RendererCore.Telemetry;

/// <summary>Counters and per-stage timings of one render (charter §12 PerfScope/FramePerf). Thread-safe adds.</summary>
public sealed class RenderStats
{
    private long _rays, _steps, _segments, _candidates, _hits, _rejectedSteps, _escaped, _maxSteps, _failures, _secondary, _secondarySteps, _depthLimited, _laneRays;
    private readonly object _gate = new();
    private readonly Dictionary<string, double> _stageMs = new();

    public long Rays => Interlocked.Read(ref _rays);
    /// <summary>Integration steps of every ray: camera rays and the shadow and secondary rays spawned at their hits.</summary>
    public long Steps => Interlocked.Read(ref _steps);
    public long Segments => Interlocked.Read(ref _segments);
    /// <summary>Broadphase candidates handed to the narrowphase.</summary>
    public long Candidates => Interlocked.Read(ref _candidates);
    public long Hits => Interlocked.Read(ref _hits);
    public long RejectedSteps => Interlocked.Read(ref _rejectedSteps);
    public long Escaped => Interlocked.Read(ref _escaped);
    public long MaxStepsReached => Interlocked.Read(ref _maxSteps);
    /// <summary>Camera rays integrated several per SIMD register (<see cref="RowCounters.LaneRays"/>); 0 when every row ran one ray at a time.</summary>
    public long LaneRays => Interlocked.Read(ref _laneRays);
    public long NumericalFailures => Interlocked.Read(ref _failures);
    /// <summary>Rays spawned at mirror and dielectric surfaces.</summary>
    public long SecondaryRays => Interlocked.Read(ref _secondary);
    /// <summary>The part of <see cref="Steps"/> taken by shadow and secondary rays (the rest are camera rays', the step-count AOV's sum).</summary>
    public long SecondarySteps => Interlocked.Read(ref _secondarySteps);
    /// <summary>Branches of such paths cut by the path depth limit (<see cref="Transport.TerminationCode.PathDepth"/>).</summary>
    public long PathDepthLimited => Interlocked.Read(ref _depthLimited);
    /// <summary>Largest constraint drift of any ray (see TransportResult.MaxConstraintDrift).</summary>
    public double MaxConstraintDrift => Volatile.Read(ref _maxDrift);
    private double _maxDrift;
    /// <summary>Most segments any single ray produced.</summary>
    public long MaxSegmentsPerRay => Interlocked.Read(ref _maxSegments);
    private long _maxSegments;

    /// <summary>
    /// Camera rays whose Pass-2 (the first-hit search along the chain) ran on a device, and those the device handed to the
    /// host's Pass-2 (rays that need curved-hit refinement); both 0 unless <see cref="HasDevicePass2"/>.
    /// </summary>
    public long DevicePass2Rays => Interlocked.Read(ref _devicePass2);
    /// <inheritdoc cref="DevicePass2Rays"/>
    public long HostPass2Rays => Interlocked.Read(ref _hostPass2);
    /// <summary>Whether a backend split Pass-2 between a device and the host (<see cref="AddPass2Split"/>), even if one side got no ray.</summary>
    public bool HasDevicePass2 => Volatile.Read(ref _splitReported) != 0;
    private long _devicePass2, _hostPass2;
    private int _splitReported;

    /// <summary>Where Pass-2 ran, in words, for a render's summary (null unless <see cref="HasDevicePass2"/>).</summary>
    public string? Pass2Summary => HasDevicePass2
        ? $"pass-2 on the device for {DevicePass2Rays} camera rays, on the host for {HostPass2Rays} (the rays the device routed there for curved-hit refinement)"
        : null;

    /// <summary>Counts a band's rays searched on a device and those handed to the host's Pass-2 (one call per band).</summary>
    public void AddPass2Split(long deviceRays, long hostRays)
    {
        Interlocked.Add(ref _devicePass2, deviceRays);
        Interlocked.Add(ref _hostPass2, hostRays);
        Volatile.Write(ref _splitReported, 1);
    }

    /// <summary>Milliseconds per stage, in the order stages first reported.</summary>
    public IReadOnlyList<KeyValuePair<string, double>> StageMilliseconds
    {
        get { lock (_gate) return new List<KeyValuePair<string, double>>(_stageMs); }
    }

    /// <summary>
    /// Milliseconds of the stages that integrate rays: "trace" (a streaming frame's fused Pass-1 and Pass-2) plus
    /// "pass1" (a deferred frame's Pass-1). The denominator of steps per second.
    /// </summary>
    public double TransportMilliseconds
    {
        get
        {
            double ms = 0;
            foreach (var (stage, v) in StageMilliseconds) if (stage is "trace" or "pass1") ms += v;
            return ms;
        }
    }

    public void AddStage(string stage, double milliseconds)
    {
        lock (_gate) _stageMs[stage] = (_stageMs.TryGetValue(stage, out double v) ? v : 0) + milliseconds;
    }

    /// <summary>Adds another render's counters and stage times to these.</summary>
    public void Merge(RenderStats other)
    {
        Add(new RowCounters
        {
            Rays = other.Rays, Steps = other.Steps, Segments = other.Segments, Candidates = other.Candidates, Hits = other.Hits,
            RejectedSteps = other.RejectedSteps, Escaped = other.Escaped, MaxSteps = other.MaxStepsReached, Failures = other.NumericalFailures,
            SecondaryRays = other.SecondaryRays, SecondarySteps = other.SecondarySteps, PathDepthLimited = other.PathDepthLimited, MaxConstraintDrift = other.MaxConstraintDrift, MaxSegmentsPerRay = other.MaxSegmentsPerRay,
            LaneRays = other.LaneRays,
        });
        foreach (var (stage, ms) in other.StageMilliseconds) AddStage(stage, ms);
        if (other.HasDevicePass2) AddPass2Split(other.DevicePass2Rays, other.HostPass2Rays);
    }

    /// <summary>Merges a worker's local counts (one call per row, never per ray or step).</summary>
    public void Add(in RowCounters c)
    {
        Interlocked.Add(ref _rays, c.Rays);
        Interlocked.Add(ref _steps, c.Steps);
        Interlocked.Add(ref _segments, c.Segments);
        Interlocked.Add(ref _candidates, c.Candidates);
        Interlocked.Add(ref _hits, c.Hits);
        Interlocked.Add(ref _rejectedSteps, c.RejectedSteps);
        Interlocked.Add(ref _escaped, c.Escaped);
        Interlocked.Add(ref _maxSteps, c.MaxSteps);
        Interlocked.Add(ref _failures, c.Failures);
        Interlocked.Add(ref _secondary, c.SecondaryRays);
        Interlocked.Add(ref _secondarySteps, c.SecondarySteps);
        Interlocked.Add(ref _depthLimited, c.PathDepthLimited);
        Interlocked.Add(ref _laneRays, c.LaneRays);
        long segSeen = Interlocked.Read(ref _maxSegments);
        while (c.MaxSegmentsPerRay > segSeen)
        {
            long prior = Interlocked.CompareExchange(ref _maxSegments, c.MaxSegmentsPerRay, segSeen);
            if (prior == segSeen) break;
            segSeen = prior;
        }
        double seen = Volatile.Read(ref _maxDrift);
        while (c.MaxConstraintDrift > seen)
        {
            double prior = Interlocked.CompareExchange(ref _maxDrift, c.MaxConstraintDrift, seen);
            if (prior == seen) break;
            seen = prior;
        }
    }
}

/// <summary>Counts kept locally by one worker for one row.</summary>
public struct RowCounters
{
    public long Rays, Steps, Segments, Candidates, Hits, RejectedSteps, Escaped, MaxSteps, Failures;
    /// <summary>Rays spawned at mirrors and dielectrics, their and the shadow rays' steps (also in <see cref="Steps"/>), and branches cut by the path depth limit.</summary>
    public long SecondaryRays, SecondarySteps, PathDepthLimited;
    public double MaxConstraintDrift;
    public long MaxSegmentsPerRay;
    /// <summary>Camera rays integrated several per SIMD register (the lane-parallel Kerr–Schild and GRIN rows; also in <see cref="Rays"/>).</summary>
    public long LaneRays;
}
