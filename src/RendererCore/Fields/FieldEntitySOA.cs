using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>Fields as struct-of-arrays, ordered by ordinal comparison of <see cref="Paths"/> (charter §3.2, §5.1).</summary>
public sealed class FieldEntitySOA
{
    public int Count => Paths.Length;
    public string[] Paths { get; init; } = [];
    public MetricModel[] Model { get; init; } = [];
    public FieldShapeType[] Shape { get; init; } = [];
    public FieldCurveType[] Curve { get; init; } = [];
    public FieldFlags[] Flags { get; init; } = [];
    public Affine3[] WorldFromLocal { get; init; } = [];
    public Affine3[] LocalFromWorld { get; init; } = [];
    /// <summary>World-space box of each field's support.</summary>
    public Aabb3[] WorldBounds { get; init; } = [];
    /// <summary>Float offset of each field's block in the <see cref="PackedParamBuffer"/>.</summary>
    public int[] ParamOffset { get; init; } = [];
    /// <summary>Index into <see cref="Expressions"/>, or −1.</summary>
    public int[] ExpressionIndex { get; init; } = [];
    /// <summary>Compiled Expression curves referenced by <see cref="ExpressionIndex"/>.</summary>
    public CompiledIndexExpression[] Expressions { get; init; } = [];

    public static FieldEntitySOA Empty() => new();
}
