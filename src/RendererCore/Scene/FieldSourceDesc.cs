using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// One authored field (the charter's FieldSource3D), host-independent: the scene file and the Godot
/// node both fill this and hand it to the snapshot builder.
/// </summary>
public sealed record FieldSourceDesc
{
    /// <summary>Entity path; snapshot order is the ordinal order of these paths.</summary>
    public string Path { get; init; } = "";
    public MetricModel Model { get; init; } = MetricModel.GRIN;
    public FieldShapeType Shape { get; init; } = FieldShapeType.SphereRadial;
    public FieldCurveType Curve { get; init; } = FieldCurveType.Linear;
    public double A { get; init; } = 1;
    public double B { get; init; } = -1;
    public double C { get; init; }
    public double RInner { get; init; }
    public double ROuter { get; init; } = 1;
    public double Amplitude { get; init; } = 0.1;
    /// <summary>Lens-profile scale radius R; 0 means "use ROuter".</summary>
    public double ProfileRadius { get; init; }
    /// <summary>Formula for n when <see cref="Curve"/> is Expression.</summary>
    public string? Expression { get; init; }
    public FieldFlags Flags { get; init; }
    /// <summary>Velocity of the medium (Gordon transport only); null: at rest.</summary>
    public MediumVelocityDesc? Velocity { get; init; }
    /// <summary>
    /// Lets the Gordon transport accept n &lt; 1 inside this field (phase velocity above c); refused otherwise.
    /// </summary>
    public bool AllowSubluminalIndex { get; init; }
    public Affine3 WorldFromLocal { get; init; } = Affine3.Identity;
}
