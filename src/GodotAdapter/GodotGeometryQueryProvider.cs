using System;
using System.Collections.Generic;
using Godot;
#if REAL_T_IS_DOUBLE
using real_t = System.Double;
#else
using real_t = System.Single;
#endif
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Accel;

namespace XPrimeRay.GodotAdapter;

/// <summary>
/// Pass-2 narrowphase through Godot's physics (charter §9.2, §13.4): each segment's chord is cast with
/// <see cref="PhysicsDirectSpaceState3D.IntersectRay"/>, gated by the GeometryTLAS — a hit counts only if its
/// collider belongs to a geometry entity that the broadphase (with the segment's RadiusBound) proposed;
/// other colliders are excluded and the ray is cast again. Godot's physics may be queried only from the main
/// thread, so use it with the Legacy backend (<see cref="SerialPass2Bands"/>). Colliders map to entities by
/// node: a CollisionObject3D inside a mapped MeshInstance3D, or the nearest one above it.
/// Runs only inside Godot; it cannot be exercised by the engine-free tests.
/// </summary>
public readonly struct GodotGeometryQueryProvider : IGeometryQueryProvider
{
    /// <summary>Broadphase candidates kept per segment; more means "all entities are candidates".</summary>
    private const int MaxCandidates = 128;
    /// <summary>Non-candidate colliders skipped per segment before giving up (each costs one more cast).</summary>
    private const int MaxExclusions = 8;
    /// <summary>Overlaps asked of IntersectShape; a full list is taken as a touch.</summary>
    private const int MaxOverlaps = 32;
    /// <summary>Relative padding of the capsule radius against real_t rounding of the chord and Godot's contact tolerance.</summary>
    private const double RadiusPad = 1e-4;

    private readonly Session _s;

    private GodotGeometryQueryProvider(Session s) { _s = s; }

    /// <summary>Entity paths ("objects/Main/Ball") that have no collider: the Legacy backend cannot see them.</summary>
    public IReadOnlyList<string> EntitiesWithoutCollider => _s.Unmapped;

    /// <summary>Binds the snapshot's geometry entities to the colliders under <paramref name="root"/> (main thread).</summary>
    public static GodotGeometryQueryProvider Create(SceneSnapshot snapshot, Node root, PhysicsDirectSpaceState3D space)
    {
        var entityOf = new Dictionary<ulong, int>();
        var unmapped = new List<string>();
        string prefix = "objects/" + root.Name;
        for (int e = 0; e < snapshot.Geometry.Paths.Length; e++)
        {
            string path = snapshot.Geometry.Paths[e];
            Node? node = path == prefix ? root
                : path.StartsWith(prefix + "/", StringComparison.Ordinal) ? root.GetNodeOrNull(path[(prefix.Length + 1)..]) : null;
            // A mesh with several surfaces places "<node>/0", "<node>/1", …: the surfaces share the node's colliders.
            int slash = path.LastIndexOf('/');
            if (node is null && slash > prefix.Length && int.TryParse(path.AsSpan(slash + 1), out _))
                node = root.GetNodeOrNull(path[(prefix.Length + 1)..slash]);
            int before = entityOf.Count;
            if (node is not null)
            {
                AddColliders(node, e, entityOf);
                for (Node? up = node.GetParent(); up is not null && entityOf.Count == before; up = up.GetParent())
                    if (up is CollisionObject3D body) entityOf.TryAdd(body.GetInstanceId(), e);
            }
            if (entityOf.Count == before) unmapped.Add(path);
        }
        return new GodotGeometryQueryProvider(new Session(space, snapshot.GeometryTLAS, snapshot.Geometry.InstanceIndex, entityOf, unmapped));
    }

    private static void AddColliders(Node node, int entity, Dictionary<ulong, int> into)
    {
        if (node is CollisionObject3D body) into.TryAdd(body.GetInstanceId(), entity);
        foreach (Node child in node.GetChildren()) AddColliders(child, entity, into);
    }

    /// <summary>
    /// TLAS-gated envelope test. No broadphase candidate: false. A zero RadiusBound (a straight segment): the TLAS
    /// answer stands, as the chord itself is ClosestHit's business. Otherwise a sphere of radius RadiusBound is swept
    /// along the chord with <see cref="PhysicsDirectSpaceState3D.CastMotion"/> (the swept sphere is exactly the
    /// capsule): no contact anywhere means no surface within the bound; a contact is confirmed with
    /// <see cref="PhysicsDirectSpaceState3D.IntersectShape"/> of the capsule (a sphere for a zero-length chord), which
    /// counts only colliders of broadphase candidates. Godot answers in real_t with its own shape margins, so the radius
    /// is padded by <see cref="RadiusPad"/>; a saturated result list counts as a touch. The physics shapes stand in for
    /// the rendered surfaces: a collider smaller than its mesh can hide a touch.
    /// </summary>
    public bool CapsuleTouchesSurface(in RaySeg segment)
    {
        Session s = _s;
        if (s.Tlas is null) return false;
        Span<int> found = stackalloc int[MaxCandidates];
        int count = s.Tlas.CollectSegment(segment.A, segment.B, segment.RadiusBound, found);
        if (count == 0) return false;
        if (!(segment.RadiusBound > 0)) return true;

        Double3 ab = segment.B - segment.A;
        double length = ab.Length();
        double radius = segment.RadiusBound * (1 + RadiusPad) + RadiusPad * (length + segment.A.Length());
        s.Sphere.Radius = (real_t)radius;
        s.Motion.Shape = s.Sphere;
        s.Motion.Transform = new Transform3D(Basis.Identity, Conversions.ToVector3(segment.A));
        s.Motion.Motion = Conversions.ToVector3(ab);
        float[] fractions = s.Space.CastMotion(s.Motion);
        // [1, 1]: the sweep met nothing (a sphere already touching at A reports [0, 0]).
        if (fractions.Length == 2 && fractions[0] >= 1 && fractions[1] >= 1) return false;

        if (length > radius * 1e-6)
        {
            // CapsuleShape3D lies along its local +Y, with Height the whole length, caps included.
            Double3 y = ab / length;
            Double3 x = Double3.Cross(Math.Abs(y.X) < 0.9 ? new Double3(1, 0, 0) : new Double3(0, 1, 0), y).Normalized();
            var z = Double3.Cross(x, y);
            s.Capsule.Radius = (real_t)radius;
            s.Capsule.Height = (real_t)(length + 2 * radius);
            s.Overlap.Shape = s.Capsule;
            s.Overlap.Transform = new Transform3D(Conversions.ToVector3(x), Conversions.ToVector3(y), Conversions.ToVector3(z),
                Conversions.ToVector3((segment.A + segment.B) * 0.5));
        }
        else
        {
            s.Overlap.Shape = s.Sphere;
            s.Overlap.Transform = new Transform3D(Basis.Identity, Conversions.ToVector3(segment.A));
        }
        var results = s.Space.IntersectShape(s.Overlap, MaxOverlaps);
        if (results.Count >= MaxOverlaps) return true;
        Span<int> listed = found[..Math.Min(count, MaxCandidates)];
        foreach (Godot.Collections.Dictionary r in results)
            if (s.EntityOf.TryGetValue(r["collider_id"].AsUInt64(), out int entity) && (count > MaxCandidates || listed.Contains(entity)))
                return true;
        return false;
    }

    public bool ClosestHit(in RaySeg segment, out GeometryHit hit, out int candidates)
    {
        hit = default;
        candidates = 0;
        Session s = _s;
        if (s.Tlas is null) return false;
        Span<int> found = stackalloc int[MaxCandidates];
        int count = s.Tlas.CollectSegment(segment.A, segment.B, segment.RadiusBound, found);
        candidates = count;
        if (count == 0) return false;
        Span<int> listed = found[..Math.Min(count, MaxCandidates)];

        Double3 ab = segment.B - segment.A;
        double len2 = Double3.Dot(ab, ab);
        if (!(len2 > 0)) return false;
        s.Query.From = Conversions.ToVector3(segment.A);
        s.Query.To = Conversions.ToVector3(segment.B);
        s.Exclude.Clear();
        s.Query.Exclude = s.Exclude;
        for (int attempt = 0; attempt <= MaxExclusions; attempt++)
        {
            Godot.Collections.Dictionary result = s.Space.IntersectRay(s.Query);
            if (result.Count == 0) return false;
            ulong collider = result["collider_id"].AsUInt64();
            if (s.EntityOf.TryGetValue(collider, out int entity) && (count > MaxCandidates || listed.Contains(entity)))
            {
                var p = Conversions.ToDouble3(result["position"].AsVector3());
                hit = new GeometryHit
                {
                    T = Math.Clamp(Double3.Dot(p - segment.A, ab) / len2, 0, 1),
                    Position = p,
                    Normal = Conversions.ToDouble3(result["normal"].AsVector3()).Normalized(),
                    InstanceIndex = s.InstanceOfEntity[entity],
                };
                return true;
            }
            // Not proposed by the broadphase (or not a scene entity): look past it.
            s.Exclude.Add(result["rid"].AsRid());
            s.Query.Exclude = s.Exclude;
        }
        return false;
    }

    /// <summary>The engine objects one frame's queries share; queried serially, so reuse is safe.</summary>
    private sealed class Session(PhysicsDirectSpaceState3D space, GeometryTLAS? tlas, int[] instanceOfEntity, Dictionary<ulong, int> entityOf, List<string> unmapped)
    {
        public readonly PhysicsDirectSpaceState3D Space = space;
        public readonly GeometryTLAS? Tlas = tlas;
        public readonly int[] InstanceOfEntity = instanceOfEntity;
        public readonly Dictionary<ulong, int> EntityOf = entityOf;
        public readonly List<string> Unmapped = unmapped;
        public readonly PhysicsRayQueryParameters3D Query = new() { CollideWithAreas = false, CollideWithBodies = true, HitBackFaces = true, HitFromInside = false };
        public readonly Godot.Collections.Array<Rid> Exclude = new();
        public readonly SphereShape3D Sphere = new();
        public readonly CapsuleShape3D Capsule = new();
        public readonly PhysicsShapeQueryParameters3D Motion = new() { CollideWithAreas = false, CollideWithBodies = true };
        public readonly PhysicsShapeQueryParameters3D Overlap = new() { CollideWithAreas = false, CollideWithBodies = true };
    }
}
