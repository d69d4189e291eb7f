using System.Collections.Generic;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>The result of one traced ray: how it ended, where, and its full segment chain.</summary>
public sealed record TraceReport(
    TransportResult Transport,
    TerminationCode Termination,
    IReadOnlyList<RaySeg> Segments,
    GeometryHit? Hit,
    string? HitPath,
    double PathLength,
    string Integrator,
    double Tolerance)
{
    /// <summary>Curved-spacetime details when the ray followed a metric (null for Tiers 0–1).</summary>
    public GeodesicTraceInfo? Geodesic { get; init; }

    /// <summary>Index jumps the ray refracted or reflected at, in path order (GRIN transport; empty elsewhere).</summary>
    public IReadOnlyList<TraceInterfaceEvent> Interfaces { get; init; } = [];
    /// <summary>Universes and throats when the scene has an atlas (null otherwise).</summary>
    public AtlasTraceInfo? Atlas { get; init; }
}
