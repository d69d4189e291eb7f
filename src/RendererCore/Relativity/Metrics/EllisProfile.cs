using System;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>Ellis (Ellis–Bronnikov) wormhole: r(ℓ) = √(ℓ² + a²), Φ = 0; throat radius a.</summary>
public readonly struct EllisProfile : IWormholeProfile
{
    public readonly double ThroatRadius;

    public EllisProfile(double throatRadius)
    {
        if (!(throatRadius > 0)) throw new ArgumentOutOfRangeException(nameof(throatRadius), "throat radius must be > 0");
        ThroatRadius = throatRadius;
    }

    public double Radius(double l, out double drdl)
    {
        double r = Math.Sqrt(l * l + ThroatRadius * ThroatRadius);
        drdl = l / r;
        return r;
    }

    public double Redshift(double l, out double dphidl)
    {
        dphidl = 0;
        return 0;
    }
}
