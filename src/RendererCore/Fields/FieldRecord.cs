using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>One field of a <see cref="FlatFieldTable"/>: its frame, support box, law and parameter block, all blittable.</summary>
public struct FieldRecord
{
    public Affine3 LocalFromWorld, WorldFromLocal;
    public Aabb3 WorldBounds;
    public int ParamOffset;
    public FieldFlags Flags;
    public FieldShapeType Shape;
    public FieldCurveType Curve;
    public MetricModel Model;
}
