using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Disk;

/// <summary>
/// A geometrically thin, opaque disk in the scene's equatorial plane z = 0 between two orbital radii
/// (<see cref="IMetricField.OrbitalRadius"/>), on the near side (+1) of a wormhole. Its matter moves on
/// prograde Keplerian circles (<see cref="IMetricField.KeplerianAngularVelocity"/>), which sets the
/// emitter 4-velocity for the frequency ratio. Disabled when OuterRadius ≤ InnerRadius.
/// </summary>
public readonly struct ThinDisk
{
    public readonly double InnerRadius, OuterRadius;

    public ThinDisk(double innerRadius, double outerRadius)
    {
        if (!(innerRadius >= 0) || !(outerRadius > innerRadius))
            throw new System.ArgumentOutOfRangeException(nameof(outerRadius), "need 0 ≤ innerRadius < outerRadius");
        InnerRadius = innerRadius; OuterRadius = outerRadius;
    }

    public bool Enabled => OuterRadius > InnerRadius;

    public bool Contains(double radius) => radius >= InnerRadius && radius <= OuterRadius;
}
