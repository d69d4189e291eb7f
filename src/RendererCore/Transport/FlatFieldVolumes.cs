using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// <see cref="IFieldVolumes"/> over flat stores of the enabled fields' boxes and the curvature grid's cells (with its
/// <see cref="CurvatureGridShape"/>): the form a GPU kernel reads, answering exactly as <see cref="FieldVolumes"/> does.
/// </summary>
public readonly struct FlatFieldVolumes<TBoxes, TCells>(TBoxes boxes, CurvatureGridShape grid, TCells cells) : IFieldVolumes
    where TBoxes : struct, IValueList<Aabb3> where TCells : struct, IValueList<double>
{
    public bool Contains(Double3 p) => FieldBoxQueries.Contains(in boxes, p);

    public double EntryDistance(Double3 x, Double3 d) => FieldBoxQueries.EntryDistance(in boxes, x, d);

    public double MaxCurvatureIn(in Aabb3 region) => grid.MaxIn(in cells, in region);
}
