using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Read access to a flattened set of fields, by field index: everything <see cref="FieldEvaluation"/> reads. Implemented
/// over the snapshot's arrays (<see cref="SnapshotFieldTable"/>, the CPU's <see cref="FieldSystem"/>), over
/// <see cref="FlatFieldTable"/>'s records, and over device buffers (the GPU backend), so the index, its gradient and its
/// jump surfaces are computed by one copy of the code everywhere. Struct implementations only: calls are inlined.
/// </summary>
public interface IFieldTable
{
    int Count { get; }
    FieldFlags Flags(int i);
    FieldShapeType Shape(int i);
    FieldCurveType Curve(int i);
    MetricModel Model(int i);
    Affine3 LocalFromWorld(int i);
    Affine3 WorldFromLocal(int i);
    Aabb3 WorldBounds(int i);
    /// <summary>First slot of field <paramref name="i"/>'s parameter block (slots as in <see cref="XPrimeRay.RendererCore.Fields.PackedParamBuffer"/>).</summary>
    int ParamOffset(int i);
    /// <summary>The parameter at <paramref name="slot"/> (stored as float, read widened to double).</summary>
    double Param(int slot);

    /// <summary>
    /// Absolute n of field <paramref name="i"/>'s Expression curve at local <paramref name="q"/> and its local gradient.
    /// Tables that hold no expressions (device tables, whose scenes are refused when they have one) return 1.
    /// </summary>
    double Expression(int i, Double3 q, out Double3 gradient);
}
