using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>The snapshot's struct-of-arrays fields and packed parameters as an <see cref="IFieldTable"/> (the CPU path).</summary>
public readonly struct SnapshotFieldTable(FieldEntitySOA fields, float[] parameters) : IFieldTable
{
    public FieldEntitySOA Fields => fields;
    public float[] Parameters => parameters;

    public int Count { [MethodImpl(MethodImplOptions.AggressiveInlining)] get => fields.Count; }
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public FieldFlags Flags(int i) => fields.Flags[i];
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public FieldShapeType Shape(int i) => fields.Shape[i];
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public FieldCurveType Curve(int i) => fields.Curve[i];
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public MetricModel Model(int i) => fields.Model[i];
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public Affine3 LocalFromWorld(int i) => fields.LocalFromWorld[i];
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public Affine3 WorldFromLocal(int i) => fields.WorldFromLocal[i];
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public Aabb3 WorldBounds(int i) => fields.WorldBounds[i];
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public int ParamOffset(int i) => fields.ParamOffset[i];
    [MethodImpl(MethodImplOptions.AggressiveInlining)] public double Param(int slot) => parameters[slot];

    public double Expression(int i, Double3 q, out Double3 gradient) => fields.Expressions[fields.ExpressionIndex[i]].Evaluate(q, out gradient);
}
