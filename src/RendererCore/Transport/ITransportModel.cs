namespace XPrimeRay.RendererCore.Transport;

/// <summary>The physics a transport integrates (charter §13.1).</summary>
public enum TransportModelKind : byte
{
    /// <summary>Scalar-index optical medium: the ray equation d/ds(n dx/ds) = ∇n.</summary>
    Grin = 0,
    /// <summary>Parametric preview bending, no physics.</summary>
    AnalyticBend = 1,
    /// <summary>Null geodesics of a spacetime metric (Christoffel form).</summary>
    Geodesic = 2,
    /// <summary>The Gordon adapter: null geodesics of a medium's optical metric ĝ = g + (1 − 1/n²)uu (the GRIN ⇄ GR bridge).</summary>
    GordonAdapter = 3,
}

/// <summary>Pluggable transport physics: the equations a ray state obeys, independent of how they are stepped.</summary>
public interface ITransportModel
{
    TransportModelKind ModelKind { get; }
}
