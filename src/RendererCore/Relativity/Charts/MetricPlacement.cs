using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Charts;

/// <summary>
/// Where a metric sits in the scene: a rigid motion from the metric's own frame (centre at its origin, spin axis +z,
/// equatorial plane z = 0) to scene coordinates. Distances and angles are kept, so radii, RadiusBound and path lengths
/// are the same in both frames. Identity for metrics placed at the origin with their axis on +z.
/// </summary>
public readonly struct MetricPlacement
{
    private readonly Affine3 _sceneFromMetric, _metricFromScene;

    /// <summary>False for the identity: the transport then skips the transform entirely.</summary>
    public bool IsPlaced => _isPlaced != 0;
    // A byte, not a bool: bool is not blittable, and GPU kernels take this struct by value.
    private readonly byte _isPlaced;

    /// <exception cref="ArgumentException">The transform is not a rotation plus a translation.</exception>
    public MetricPlacement(Affine3 sceneFromMetric)
    {
        if (!IsRigid(in sceneFromMetric))
            throw new ArgumentException("a metric placement must be a rotation and a translation (no scale, shear or mirror)", nameof(sceneFromMetric));
        _sceneFromMetric = sceneFromMetric;
        _metricFromScene = sceneFromMetric.Inverse();
        _isPlaced = IsIdentity(in sceneFromMetric) ? (byte)0 : (byte)1;
    }

    public Affine3 SceneFromMetric => IsPlaced ? _sceneFromMetric : Affine3.Identity;

    public Double3 PointToScene(Double3 p) => IsPlaced ? _sceneFromMetric.TransformPoint(p) : p;
    public Double3 VectorToScene(Double3 v) => IsPlaced ? _sceneFromMetric.TransformVector(v) : v;
    public Double3 PointToMetric(Double3 p) => IsPlaced ? _metricFromScene.TransformPoint(p) : p;
    public Double3 VectorToMetric(Double3 v) => IsPlaced ? _metricFromScene.TransformVector(v) : v;

    /// <summary>Columns orthonormal to 1e-9 and determinant +1: a proper rotation.</summary>
    public static bool IsRigid(in Affine3 m)
    {
        Double3 c0 = m.Column(0), c1 = m.Column(1), c2 = m.Column(2);
        const double eps = 1e-9;
        return Math.Abs(c0.Length() - 1) < eps && Math.Abs(c1.Length() - 1) < eps && Math.Abs(c2.Length() - 1) < eps
            && Math.Abs(Double3.Dot(c0, c1)) < eps && Math.Abs(Double3.Dot(c0, c2)) < eps && Math.Abs(Double3.Dot(c1, c2)) < eps
            && m.Determinant() > 0 && double.IsFinite(m.T.X) && double.IsFinite(m.T.Y) && double.IsFinite(m.T.Z);
    }

    private static bool IsIdentity(in Affine3 m) =>
        m.M00 == 1 && m.M11 == 1 && m.M22 == 1 && m.M01 == 0 && m.M02 == 0 && m.M10 == 0 && m.M12 == 0 && m.M20 == 0 && m.M21 == 0
        && m.T.X == 0 && m.T.Y == 0 && m.T.Z == 0;
}
