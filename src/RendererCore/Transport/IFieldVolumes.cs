using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>An upper bound of ray curvature over regions of space (what a segment's <see cref="RaySeg.RadiusBound"/> needs).</summary>
public interface ICurvatureBound
{
    /// <summary>Upper bound of ray curvature anywhere in <paramref name="region"/>.</summary>
    double MaxCurvatureIn(in Aabb3 region);
}

/// <summary>
/// Where rays can bend (the fields' support boxes) and how much (their curvature bound): what the GRIN transport asks of
/// space besides the index itself. <see cref="FieldVolumes"/> holds the snapshot's arrays; <see cref="FlatFieldVolumes{TBoxes, TCells}"/>
/// any store of the same values (a GPU kernel's device buffers).
/// </summary>
public interface IFieldVolumes : ICurvatureBound
{
    /// <summary>Whether <paramref name="p"/> lies in some field's box.</summary>
    bool Contains(Double3 p);

    /// <summary>Smallest t ≥ 0 at which x + t·d enters a box (+∞ if none lies ahead).</summary>
    double EntryDistance(Double3 x, Double3 d);
}
