using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// Where a velocity profile applies (a field's support, sphere or box of radius ROuter in its local frame, or all
/// space) with the profile itself.
/// </summary>
public readonly struct VelocityRegion
{
    public readonly VelocityProfile Profile;
    public readonly VelocitySupport Support;
    /// <summary>World bounds of the support (Infinite when unbounded).</summary>
    public readonly Aabb3 Bounds;

    public VelocityRegion(VelocityProfile profile, Affine3 worldFromLocal, FieldShapeType shape, double radius)
    {
        Profile = profile;
        Support = new VelocitySupport(worldFromLocal.Inverse(), shape, radius, unbounded: false);
        var local = new Aabb3(new Double3(-radius, -radius, -radius), new Double3(radius, radius, radius));
        Bounds = worldFromLocal.TransformBox(in local);
    }

    private VelocityRegion(VelocityProfile profile)
    {
        Profile = profile;
        Support = new VelocitySupport(Affine3.Identity, FieldShapeType.SphereRadial, double.PositiveInfinity, unbounded: true);
        Bounds = Aabb3.Infinite;
    }

    /// <summary>A profile that holds everywhere.</summary>
    public static VelocityRegion Everywhere(VelocityProfile profile) => new(profile);

    public bool Unbounded => Support.Unbounded;

    public bool Contains(Double3 p) => Support.Contains(p);
}

/// <summary>
/// The medium's 3-velocity field v(x) (c = 1): the profile of the first region (in snapshot order) whose support
/// contains x, rest elsewhere. Only where n ≠ 1 does v matter (the Gordon metric is η wherever n = 1), so a
/// moving field's velocity ending at its own support is harmless; moving supports overlapping other media with
/// n ≠ 1 make v jump there, a shock the adaptive integrator resolves only by rejecting steps.
/// </summary>
public readonly struct MediumVelocityField : IMediumVelocity
{
    private readonly VelocityRegion[]? _regions;

    public MediumVelocityField(VelocityRegion[] regions) { _regions = regions; }

    /// <summary>Every medium at rest.</summary>
    public static MediumVelocityField AtRest => default;

    public bool IsAtRest => _regions is null || _regions.Length == 0;
    public IReadOnlyList<VelocityRegion> Regions => _regions ?? [];

    /// <summary>
    /// The velocities of a scene's fields, in snapshot order (ordinal order of paths, as the snapshot builder
    /// orders fields; disabled fields are skipped).
    /// </summary>
    public static MediumVelocityField FromFields(IEnumerable<FieldSourceDesc> fields)
    {
        var regions = new List<VelocityRegion>();
        foreach (FieldSourceDesc f in fields.OrderBy(f => f.Path, StringComparer.Ordinal))
        {
            if (f.Velocity is null || (f.Flags & FieldFlags.Disabled) != 0) continue;
            regions.Add(new VelocityRegion(VelocityProfile.From(f.Velocity, f.WorldFromLocal.T), f.WorldFromLocal, f.Shape, f.ROuter));
        }
        return regions.Count == 0 ? AtRest : new MediumVelocityField(regions.ToArray());
    }

    /// <summary>v at <paramref name="p"/> and its Jacobian ∂v_i/∂x_j (zero at rest).</summary>
    public Double3 At(Double3 p, out VelocityGradient jacobian)
    {
        if (_regions is { } regions) return VelocityLookup.At(new Lookup(regions), p, out jacobian);
        jacobian = default;
        return default;
    }

    private readonly struct Lookup(VelocityRegion[] regions) : IVelocityRegions
    {
        public int Count => regions.Length;
        public bool Contains(int i, Double3 p) => regions[i].Support.Contains(p);
        public Double3 At(int i, Double3 p, out VelocityGradient jacobian) => regions[i].Profile.At(p, out jacobian);
    }
}
