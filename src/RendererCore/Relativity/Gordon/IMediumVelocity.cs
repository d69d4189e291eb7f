using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// A medium's 3-velocity field v(x) (c = 1) with its exact Jacobian, in scene coordinates. Struct implementations only
/// (the Gordon metrics are generic over it, so calls inline): <see cref="MediumVelocityField"/> over the CPU's regions,
/// <see cref="FlatVelocityField{TRegions}"/> over flat (device) buffers.
/// </summary>
public interface IMediumVelocity
{
    /// <summary>v at <paramref name="p"/> and its Jacobian ∂v_i/∂x_j (zero at rest).</summary>
    Double3 At(Double3 p, out VelocityGradient jacobian);
}

/// <summary>Velocity regions by index, in precedence order: what <see cref="VelocityLookup"/> reads.</summary>
public interface IVelocityRegions
{
    int Count { get; }

    /// <summary>Whether region <paramref name="i"/>'s support holds <paramref name="p"/>.</summary>
    bool Contains(int i, Double3 p);

    /// <summary>Region <paramref name="i"/>'s v at <paramref name="p"/> and its Jacobian.</summary>
    Double3 At(int i, Double3 p, out VelocityGradient jacobian);
}

/// <summary>The one rule that picks a region: the first (in snapshot order) whose support holds the point; rest elsewhere.</summary>
public static class VelocityLookup
{
    public static Double3 At<TRegions>(in TRegions regions, Double3 p, out VelocityGradient jacobian) where TRegions : struct, IVelocityRegions
    {
        int count = regions.Count;
        for (int i = 0; i < count; i++)
            if (regions.Contains(i, p)) return regions.At(i, p, out jacobian);
        jacobian = default;
        return default;
    }
}
