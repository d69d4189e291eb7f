using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// The flattening step of a snapshot's fields: one blittable <see cref="FieldRecord"/> per field and the packed float
/// parameters, as plain arrays that a GPU backend uploads unchanged (and that the CPU can evaluate through
/// <see cref="TableField{TTable}"/> too). Expression curves stay behind: <see cref="Of"/> refuses them.
/// </summary>
public readonly struct FlatFieldTable : IFieldTable
{
    public FieldRecord[] Records { get; }
    public float[] Parameters { get; }

    public FlatFieldTable(FieldRecord[] records, float[] parameters) { Records = records; Parameters = parameters; }

    /// <summary>The records of <paramref name="fields"/> with <paramref name="parameters"/>' floats.</summary>
    /// <exception cref="NotSupportedException">A field has an Expression curve (an interpreted tree of classes); the message names it.</exception>
    public static FlatFieldTable Of(FieldEntitySOA fields, PackedParamBuffer parameters)
    {
        var records = new FieldRecord[fields.Count];
        for (int i = 0; i < records.Length; i++)
        {
            if (fields.Curve[i] == FieldCurveType.Expression && (fields.Flags[i] & FieldFlags.Disabled) == 0)
                throw new NotSupportedException($"field '{fields.Paths[i]}' has an Expression curve, an interpreted expression tree that has no flat form");
            records[i] = new FieldRecord
            {
                LocalFromWorld = fields.LocalFromWorld[i], WorldFromLocal = fields.WorldFromLocal[i], WorldBounds = fields.WorldBounds[i],
                ParamOffset = fields.ParamOffset[i], Flags = fields.Flags[i], Shape = fields.Shape[i], Curve = fields.Curve[i], Model = fields.Model[i],
            };
        }
        return new FlatFieldTable(records, parameters.Data.ToArray());
    }

    public int Count => Records.Length;
    public FieldFlags Flags(int i) => Records[i].Flags;
    public FieldShapeType Shape(int i) => Records[i].Shape;
    public FieldCurveType Curve(int i) => Records[i].Curve;
    public MetricModel Model(int i) => Records[i].Model;
    public Affine3 LocalFromWorld(int i) => Records[i].LocalFromWorld;
    public Affine3 WorldFromLocal(int i) => Records[i].WorldFromLocal;
    public Aabb3 WorldBounds(int i) => Records[i].WorldBounds;
    public int ParamOffset(int i) => Records[i].ParamOffset;
    public double Param(int slot) => Parameters[slot];

    public double Expression(int i, Double3 q, out Double3 gradient) { gradient = default; return 1; }
}
