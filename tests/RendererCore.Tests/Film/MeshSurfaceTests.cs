using System;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Film;

public class MeshSurfaceTests
{
    // Expected values are computed in double from the very floats the mesh stores, so the only differences
    // are a handful of double roundings on unit-sized vectors (≈ 1e-16 each): 1e-13 is ample, while a wrong
    // weight, a missing normalisation or a wrong transform moves a component by ≥ 1e-2.
    private const double Tol = 1e-13;

    private static readonly float[] FlatTriangle = { 0, 0, 0, 1, 0, 0, 0, 1, 0 }; // in z = 0, face normal +z
    private static readonly int[] OneTriangle = { 0, 1, 2 };
    private static readonly Double3 Up = new(0, 0, 1);

    private static void AssertClose(Double3 expected, Double3 actual)
    {
        Assert.True((expected - actual).Length() < Tol, $"expected {expected}, got {actual}");
    }

    private static Double3 Stored(float x, float y, float z) => new(x, y, z);

    [Fact]
    public void InterpolatedNormalIsTheNormalisedBarycentricBlend()
    {
        float[] normals = { 0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f };
        var mesh = new TriangleMesh(FlatTriangle, OneTriangle, normals);
        double b1 = 0.2, b2 = 0.3, b0 = 0.5;
        var s = MeshSurface.At(mesh, Affine3.Identity, 0, b1, b2, Up);

        // By hand: 0.5·(0, 0, 1) + 0.2·(0.6, 0, 0.8) + 0.3·(0, 0.6, 0.8), in the stored floats, then unit length.
        double x = b1 * (double)0.6f, y = b2 * (double)0.6f, z = b0 + (b1 + b2) * (double)0.8f;
        double len = Math.Sqrt(x * x + y * y + z * z);
        AssertClose(new Double3(x / len, y / len, z / len), s.Normal);
        Assert.InRange(s.Normal.Length(), 1 - Tol, 1 + Tol);
    }

    [Fact]
    public void AtAVertexTheNormalIsThatVertexNormal()
    {
        float[] normals = { 0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f };
        var mesh = new TriangleMesh(FlatTriangle, OneTriangle, normals);
        // (0.6f, 0.8f) is unit only to float precision (≈ 6e-8), so compare with the normalised stored vector.
        Double3 n1 = Stored(0.6f, 0, 0.8f);
        AssertClose(n1 / n1.Length(), MeshSurface.At(mesh, Affine3.Identity, 0, 1, 0, Up).Normal);
        AssertClose(Up, MeshSurface.At(mesh, Affine3.Identity, 0, 0, 0, Up).Normal);
    }

    [Fact]
    public void NormalIsFlippedToTheSideOfTheFacingGeometricNormal()
    {
        float[] normals = { 0, 0, 1, 0.6f, 0, 0.8f, 0, 0.6f, 0.8f };
        var mesh = new TriangleMesh(FlatTriangle, OneTriangle, normals);
        // A ray arriving from below gets the geometric normal −z; the shading normal must follow it.
        var front = MeshSurface.At(mesh, Affine3.Identity, 0, 0.2, 0.3, Up);
        var back = MeshSurface.At(mesh, Affine3.Identity, 0, 0.2, 0.3, -Up);
        AssertClose(-front.Normal, back.Normal);
        Assert.True(Double3.Dot(back.Normal, -Up) > 0);
    }

    [Fact]
    public void WithoutVertexNormalsTheFacingGeometricNormalIsUsed()
    {
        var mesh = new TriangleMesh(FlatTriangle, OneTriangle);
        Assert.Equal(-Up, MeshSurface.At(mesh, Affine3.Identity, 0, 0.2, 0.3, -Up).Normal);
        Assert.Equal(Up, MeshSurface.At(mesh, Affine3.Identity, 0, 0.1, 0.1, Up).Normal);
    }

    [Fact]
    public void VertexNormalsThatCancelFallBackToTheGeometricNormal()
    {
        // Opposite normals at vertices 0 and 1, sampled halfway between them: the blend is exactly zero.
        float[] normals = { 0, 0, 1, 0, 0, -1, 0, 0, 1 };
        var mesh = new TriangleMesh(FlatTriangle, OneTriangle, normals);
        Assert.Equal(Up, MeshSurface.At(mesh, Affine3.Identity, 0, 0.5, 0, Up).Normal);
    }

    [Fact]
    public void NormalsMapToWorldPerpendicularToTheTransformedSurface()
    {
        // Local triangle in the plane x + z = 0 with its own normal (1, 0, 1) at every vertex. World = local
        // stretched 2× along x. Independent oracle: the cross product of the two edges mapped to world space.
        float[] pos = { 0, 0, 0, 1, 0, -1, 0, 1, 0 };
        float[] normals = { 1, 0, 1, 1, 0, 1, 1, 0, 1 };
        var mesh = new TriangleMesh(pos, OneTriangle, normals);
        var worldFromLocal = new Affine3(2, 0, 0, 0, 1, 0, 0, 0, 1, new Double3(3, -1, 4));
        Affine3 localFromWorld = worldFromLocal.Inverse();
        Double3 e1 = worldFromLocal.TransformVector(new Double3(1, 0, -1));
        Double3 e2 = worldFromLocal.TransformVector(new Double3(0, 1, 0));
        Double3 expected = Double3.Cross(e1, e2).Normalized(); // (1, 0, 2)/√5
        var s = MeshSurface.At(mesh, localFromWorld, 0, 0.3, 0.3, expected);
        AssertClose(expected, s.Normal);
        Assert.True(Math.Abs(Double3.Dot(s.Normal, e1)) < Tol && Math.Abs(Double3.Dot(s.Normal, e2)) < Tol);
    }

    [Fact]
    public void UvsInterpolateWithTheSameBarycentricWeights()
    {
        float[] uvs = { 0, 0, 1, 0, 0.5f, 1 };
        var mesh = new TriangleMesh(FlatTriangle, OneTriangle, default, uvs);
        var s = MeshSurface.At(mesh, Affine3.Identity, 0, 0.25, 0.5, Up);
        Assert.True(s.HasUv);
        // u = 0.25·1 + 0.5·0.5 = 0.5, v = 0.5·1 = 0.5 (all exact in binary).
        Assert.Equal(0.5, s.U);
        Assert.Equal(0.5, s.V);
        Assert.False(MeshSurface.At(new TriangleMesh(FlatTriangle, OneTriangle), Affine3.Identity, 0, 0.25, 0.5, Up).HasUv);
    }
}
