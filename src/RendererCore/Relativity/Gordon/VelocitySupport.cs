using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// Where a velocity profile applies, as a blittable membership test: a field's support (sphere or box of radius
/// <see cref="Radius"/> in its local frame), or all space. Shared by <see cref="VelocityRegion"/> (CPU) and
/// <see cref="FlatVelocityRegion"/> (device buffers).
/// </summary>
public readonly struct VelocitySupport
{
    public readonly Affine3 LocalFromWorld;
    public readonly FieldShapeType Shape;
    public readonly double Radius;
    private readonly byte _unbounded; // a byte, not a bool: device buffers take blittable types only

    /// <summary>The support is all space.</summary>
    public bool Unbounded => _unbounded != 0;

    public VelocitySupport(Affine3 localFromWorld, FieldShapeType shape, double radius, bool unbounded)
    {
        LocalFromWorld = localFromWorld; Shape = shape; Radius = radius; _unbounded = unbounded ? (byte)1 : (byte)0;
    }

    public bool Contains(Double3 p)
    {
        if (Unbounded) return true;
        Double3 q = LocalFromWorld.TransformPoint(p);
        return Shape == FieldShapeType.SphereRadial ? q.Length() <= Radius : q.MaxAbsComponent() <= Radius;
    }
}
