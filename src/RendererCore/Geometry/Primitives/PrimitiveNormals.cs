using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry.Primitives;

/// <summary>Conversion of local-space normals to world space.</summary>
/// <remarks>
/// A normal is a covector (the gradient of the implicit function), so it maps with the inverse transpose
/// of the linear part of WorldFromLocal. That inverse is the linear part of LocalFromWorld, hence
/// n_world ∝ LocalFromWorldᵀ · n_local, which <see cref="Affine3.TransposeTransformVector"/> applies.
/// Under non-uniform scale this differs from transforming the normal as a vector. Because the world
/// implicit function is F∘LocalFromWorld, an outward local normal stays outward even for mirroring
/// (negative-determinant) transforms.
/// </remarks>
public static class PrimitiveNormals
{
    /// <summary>Unit world-space normal for a local-space normal, given the entity's LocalFromWorld map.</summary>
    public static Double3 LocalToWorld(in Affine3 localFromWorld, Double3 localNormal) =>
        localFromWorld.TransposeTransformVector(localNormal).Normalized();
}
