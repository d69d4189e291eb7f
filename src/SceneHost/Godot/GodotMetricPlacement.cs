using System;
using System.Globalization;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// A MetricSource3D's global transform → <see cref="MetricDesc.Placement"/> (scene from metric). The metric's own frame
/// has its centre at the origin, its spin axis on +z and its disk in z = 0; Godot is +Y up, so the node's origin is the
/// centre and its local +Y the spin axis, and an unrotated node lays the disk in Godot's horizontal XZ plane. With the
/// node's axes X, Y, Z: metric +x → X, metric +y → −Z, metric +z → Y (right-handed both ways: X × (−Z) = Y).
/// </summary>
public static class GodotMetricPlacement
{
    /// <summary>
    /// How far from orthonormal the node's basis may be and still count as a rotation. Godot keeps transforms in single
    /// precision (about 6e-8 per entry, more after composing parents) and a .tscn writes them with 6 decimals (5e-7), so
    /// a saved rotation is orthonormal only to about 1e-6; 1e-5 accepts that with margin and refuses any scale a user
    /// sets on purpose. The accepted basis is re-orthonormalised, so the placement is rigid to rounding.
    /// </summary>
    public const double RigidTolerance = 1e-5;

    /// <summary>The metric frame in node axes: metric (x, y, z) = node (X, −Z, Y).</summary>
    public static readonly Affine3 NodeFromMetric = Affine3.FromColumns(new Double3(1, 0, 0), new Double3(0, 0, -1), new Double3(0, 1, 0), default);

    /// <summary>
    /// The placement of a metric whose node has global transform <paramref name="world"/>; null when that transform is
    /// not a rotation and a translation, with <paramref name="problem"/> saying how it is not.
    /// </summary>
    public static Affine3? SceneFromMetric(Affine3 world, out string problem)
    {
        Double3 x = world.Column(0), y = world.Column(1), z = world.Column(2);
        problem = "";
        if (!(x.IsFinite() && y.IsFinite() && z.IsFinite() && world.T.IsFinite()))
            problem = "its global transform is not finite";
        else if (Math.Abs(x.Length() - 1) > RigidTolerance || Math.Abs(y.Length() - 1) > RigidTolerance || Math.Abs(z.Length() - 1) > RigidTolerance)
            problem = string.Create(CultureInfo.InvariantCulture, $"its global transform scales its axes by ({x.Length():G6}, {y.Length():G6}, {z.Length():G6})");
        else if (Math.Abs(Double3.Dot(x, y)) > RigidTolerance || Math.Abs(Double3.Dot(x, z)) > RigidTolerance || Math.Abs(Double3.Dot(y, z)) > RigidTolerance)
            problem = "its global transform shears (its axes are not perpendicular)";
        else if (world.Determinant() < 0)
            problem = "its global transform mirrors (a negative scale)";
        if (problem.Length > 0) return null;
        // The spin axis (Y) is kept exactly in direction; X and Z are made perpendicular to it.
        Double3 up = y.Normalized();
        Double3 right = Double3.Cross(y, z).Normalized();
        var back = Double3.Cross(right, up);
        return Affine3.FromColumns(right, up, back, world.T).Compose(NodeFromMetric);
    }
}
