using XPrimeRay.RendererCore.Geometry;

namespace XPrimeRay.GpuBackend.Traversal;

/// <summary>The parts of a <see cref="RefinePolicy"/> a device Pass-2 reads, blittable (flags as ints) for kernel arguments.</summary>
public struct DeviceRefinePolicy
{
    public double Tau;
    public int Refine, AnyGeometry, GeometryUniverses;

    public static DeviceRefinePolicy Of(RefinePolicy p) => new()
    {
        Tau = p.Tau, Refine = p.Enabled ? 1 : 0, AnyGeometry = p.AnyGeometry ? 1 : 0, GeometryUniverses = p.GeometryUniverses,
    };
}
