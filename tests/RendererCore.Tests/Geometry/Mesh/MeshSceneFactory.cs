using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Tests.Geometry.Mesh;

/// <summary>Random scenes of mesh instances and analytic primitives with random (possibly mirroring) transforms.</summary>
internal static class MeshSceneFactory
{
    public static Affine3 RandomTransform(Random rng, double spread = 2)
    {
        var scale = new Double3(0.4 + 1.2 * rng.NextDouble(), 0.4 + 1.2 * rng.NextDouble(), 0.4 + 1.2 * rng.NextDouble());
        if (rng.Next(4) == 0) scale = new Double3(-scale.X, scale.Y, scale.Z);
        var rot = new Double3(360 * rng.NextDouble(), 360 * rng.NextDouble(), 360 * rng.NextDouble());
        var t = new Double3(spread * (2 * rng.NextDouble() - 1), spread * (2 * rng.NextDouble() - 1), spread * (2 * rng.NextDouble() - 1));
        return Affine3.FromTrs(t, rot, scale);
    }

    public static SceneDescription RandomScene(Random rng, int meshInstances, int primitives)
    {
        var meshes = new List<MeshDesc>
        {
            new() { Name = "sphere", Mesh = ProceduralMeshes.UvSphere(6, 9, 0.8f, (x, y, z) => 1 + 0.2f * x * y) },
            new() { Name = "cube", Mesh = ProceduralMeshes.Cube(3, 0.6f) },
            new() { Name = "grid", Mesh = ProceduralMeshes.Grid(5, 4, -1, -1, 0, 0.5f) },
        };
        var instances = new List<MeshInstanceDesc>();
        for (int i = 0; i < meshInstances; i++)
            instances.Add(new MeshInstanceDesc { Path = $"objects/m{i:D2}", MeshIndex = rng.Next(meshes.Count), WorldFromLocal = RandomTransform(rng) });
        var prims = new List<PrimitiveDesc>();
        PrimitiveKind[] kinds = [PrimitiveKind.Sphere, PrimitiveKind.Box, PrimitiveKind.Disk, PrimitiveKind.Plane];
        for (int i = 0; i < primitives; i++)
        {
            PrimitiveKind kind = kinds[rng.Next(i == 0 ? kinds.Length : kinds.Length - 1)];
            prims.Add(new PrimitiveDesc
            {
                Path = $"objects/p{i:D2}", Kind = kind, InnerRadius = kind == PrimitiveKind.Disk ? 0.3 : 0,
                WorldFromLocal = kind == PrimitiveKind.Plane ? Affine3.Translation(new Double3(0, -3, 0)) : RandomTransform(rng),
            });
        }
        return new SceneDescription { Meshes = meshes, MeshInstances = instances, Primitives = prims };
    }

    public static Double3 RandomPoint(Random rng, double half) =>
        new(half * (2 * rng.NextDouble() - 1), half * (2 * rng.NextDouble() - 1), half * (2 * rng.NextDouble() - 1));
}
