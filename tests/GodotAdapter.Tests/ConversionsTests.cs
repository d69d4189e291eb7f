using System;
using Godot;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.GodotAdapter.Tests;

/// <summary>
/// Oracle: Godot's own math. GodotSharp's Basis/Transform3D operators are managed code, so a Godot transform
/// applied by Godot must equal its converted Affine3 applied by the core. Tolerances: Godot computes in
/// float (real_t), ~6e-8 relative per operation; 1e-5 absolute covers a few operations on values ≤ 10.
/// </summary>
public class ConversionsTests
{
    private const double Tol = 1e-5;

    private static Transform3D Sample()
    {
        Basis b = Basis.FromEuler(new Vector3(0.3f, -1.1f, 0.7f)).Scaled(new Vector3(1.5f, 0.5f, 2f));
        return new Transform3D(b, new Vector3(1, -2, 3.5f));
    }

    [Fact]
    public void TransformedPointsAgreeWithGodot()
    {
        Transform3D t = Sample();
        var a = Conversions.ToAffine3(t);
        foreach (var p in new[] { new Vector3(0, 0, 0), new Vector3(1, 0, 0), new Vector3(-0.4f, 2.5f, 1.25f) })
            AssertClose(t * p, a.TransformPoint(Conversions.ToDouble3(p)));
    }

    [Fact]
    public void BasisColumnsAreTheImagesOfTheAxes()
    {
        Basis b = Sample().Basis;
        var a = Conversions.ToAffine3(b);
        AssertClose(b.X, a.Column(0));
        AssertClose(b.Y, a.Column(1));
        AssertClose(b.Z, a.Column(2));
        Assert.Equal(default, a.T);
    }

    [Fact]
    public void CompositionMatchesGodotMultiplication()
    {
        Transform3D parent = Sample();
        var child = new Transform3D(new Basis(Vector3.Up, 0.9f), new Vector3(0.5f, 0.25f, -1));
        Affine3 composed = Conversions.ToAffine3(parent).Compose(Conversions.ToAffine3(child));
        var p = new Vector3(0.3f, -0.7f, 2);
        AssertClose((parent * child) * p, composed.TransformPoint(Conversions.ToDouble3(p)));
    }

    [Fact]
    public void RoundTripIsExactForFloatValues()
    {
        // float → double → float is exact, so converting back must reproduce every element bit for bit.
        Transform3D t = Sample();
        var back = Conversions.ToTransform3D(Conversions.ToAffine3(t));
        Assert.Equal(t.Basis.Row0, back.Basis.Row0);
        Assert.Equal(t.Basis.Row1, back.Basis.Row1);
        Assert.Equal(t.Basis.Row2, back.Basis.Row2);
        Assert.Equal(t.Origin, back.Origin);
    }

    [Fact]
    public void InverseAgreesWithGodotAffineInverse()
    {
        Transform3D t = Sample();
        Affine3 inv = Conversions.ToAffine3(t).Inverse();
        var p = new Vector3(2, 1, -3);
        AssertClose(t.AffineInverse() * p, inv.TransformPoint(Conversions.ToDouble3(p)));
    }

    [Fact]
    public void CameraForwardIsMinusBasisZ()
    {
        // Godot looks down −Z; the core camera uses the same convention, so −Z of the converted basis is Godot's forward.
        var t = Transform3D.Identity.LookingAt(new Vector3(1, -1, -2), Vector3.Up);
        var a = Conversions.ToAffine3(t);
        AssertClose(-t.Basis.Z, a.TransformVector(new Double3(0, 0, -1)));
        AssertClose(new Vector3(1, -1, -2).Normalized(), a.TransformVector(new Double3(0, 0, -1)));
    }

    [Fact]
    public void ColoursAndVectorsKeepTheirComponents()
    {
        var c = Conversions.ToGodotColor(new Color(0.25f, 0.5f, 0.75f, 1));
        Assert.Equal((0.25, 0.5, 0.75, 1.0), (c.R, c.G, c.B, c.A));
        Assert.Equal(new Vector3(1.5f, -2, 3), Conversions.ToVector3(new Double3(1.5, -2, 3)));
    }

    private static void AssertClose(Vector3 expected, Double3 actual)
    {
        Assert.True(Math.Abs(expected.X - actual.X) < Tol && Math.Abs(expected.Y - actual.Y) < Tol && Math.Abs(expected.Z - actual.Z) < Tol,
            $"expected {expected}, got ({actual.X}, {actual.Y}, {actual.Z})");
    }
}
