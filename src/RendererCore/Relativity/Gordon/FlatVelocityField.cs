using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>One velocity region with a closed-form law, blittable (what a GPU backend uploads).</summary>
public readonly struct FlatVelocityRegion(VelocitySupport support, AnalyticVelocity law)
{
    public readonly VelocitySupport Support = support;
    public readonly AnalyticVelocity Law = law;

    /// <summary>The flat regions of <paramref name="velocity"/>, in its order.</summary>
    /// <exception cref="NotSupportedException">A region's profile is an Expression (interpreted formulas have no flat form).</exception>
    public static FlatVelocityRegion[] Of(MediumVelocityField velocity)
    {
        var regions = velocity.Regions;
        var flat = new FlatVelocityRegion[regions.Count];
        for (int i = 0; i < flat.Length; i++)
        {
            VelocityRegion r = regions[i];
            if (r.Profile.Kind == MediumVelocityKind.Expression)
                throw new NotSupportedException("an Expression velocity (interpreted formulas) has no flat form; use Uniform, RigidRotation or Vortex");
            flat[i] = new FlatVelocityRegion(r.Support, r.Profile.Analytic);
        }
        return flat;
    }
}

/// <summary>
/// <see cref="IMediumVelocity"/> over a flat list of <see cref="FlatVelocityRegion"/> (device buffers in a GPU kernel),
/// answering exactly as <see cref="MediumVelocityField"/> does for the same regions: same lookup, same laws.
/// </summary>
public readonly struct FlatVelocityField<TRegions>(TRegions regions) : IMediumVelocity where TRegions : struct, IValueList<FlatVelocityRegion>
{
    public Double3 At(Double3 p, out VelocityGradient jacobian) => VelocityLookup.At(new Lookup(regions), p, out jacobian);

    private readonly struct Lookup(TRegions regions) : IVelocityRegions
    {
        public int Count => regions.Count;
        public bool Contains(int i, Double3 p) => regions[i].Support.Contains(p);
        public Double3 At(int i, Double3 p, out VelocityGradient jacobian) => regions[i].Law.At(p, out jacobian);
    }
}
