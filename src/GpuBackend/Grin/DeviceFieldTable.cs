using ILGPU;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// A <see cref="FlatFieldTable"/> uploaded to the device: RendererCore's <see cref="FieldEvaluation"/> reads it inside the
/// kernel exactly as the CPU reads the snapshot's arrays. Holds no expressions (scenes with one are refused).
/// </summary>
public readonly struct DeviceFieldTable(ArrayView<FieldRecord> records, int count, ArrayView<float> parameters) : IFieldTable
{
    public int Count => count;
    public FieldFlags Flags(int i) => records[i].Flags;
    public FieldShapeType Shape(int i) => records[i].Shape;
    public FieldCurveType Curve(int i) => records[i].Curve;
    public MetricModel Model(int i) => records[i].Model;
    public Affine3 LocalFromWorld(int i) => records[i].LocalFromWorld;
    public Affine3 WorldFromLocal(int i) => records[i].WorldFromLocal;
    public Aabb3 WorldBounds(int i) => records[i].WorldBounds;
    public int ParamOffset(int i) => records[i].ParamOffset;
    public double Param(int slot) => parameters[slot];

    public double Expression(int i, Double3 q, out Double3 gradient) { gradient = default; return 1; }
}
