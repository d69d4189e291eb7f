using System;
using System.Linq;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>A built <see cref="AtlasDesc"/>: one snapshot per universe (its own TLAS, BLAS, materials, light and sky).</summary>
public sealed class AtlasSnapshot
{
    private readonly SceneSnapshot[] _children;

    private AtlasSnapshot(AtlasDesc desc, SceneSnapshot[] children, bool[] occupied) { Desc = desc; _children = children; _occupied = occupied; }

    private readonly bool[] _occupied;

    public AtlasDesc Desc { get; }

    /// <summary>
    /// Per mouth (index 2·wormhole for mouth A, + 1 for B): whether an object reaches into its ball
    /// (<see cref="AtlasPassageChoice.OccupiedMouths"/>; every mouth when built from the atlas alone, without the root scene's objects).
    /// A copy.
    /// </summary>
    public bool[] OccupiedMouths => (bool[])_occupied.Clone();
    public int UniverseCount => _children.Length + 1;

    /// <summary>Universe <paramref name="universe"/>'s snapshot: <paramref name="root"/> for 0, else the child scene's.</summary>
    public SceneSnapshot Universe(SceneSnapshot root, int universe) => universe == 0 ? root : _children[universe - 1];

    /// <summary>
    /// The atlas of <paramref name="root"/>, its ball passage resolved (<see cref="AtlasPassageChoice"/>) where the scene
    /// leaves it unset, so the transport runs what the effective config names.
    /// </summary>
    /// <param name="root">The scene holding the atlas (universe 0).</param>
    /// <param name="maxThreads">Threads each universe's BLAS builds may use (−1: every core), as the root's.</param>
    /// <exception cref="ArgumentException">The scene has no atlas.</exception>
    /// <exception cref="SnapshotBuildException">As <see cref="Build(AtlasDesc, int)"/>.</exception>
    public static AtlasSnapshot Build(SceneDescription root, int maxThreads = -1)
    {
        AtlasDesc desc = root.Atlas ?? throw new ArgumentException("the scene has no atlas", nameof(root));
        return Build(desc with { Passage = AtlasPassageChoice.Choose(root).Passage }, maxThreads, AtlasPassageChoice.OccupiedMouths(root));
    }

    /// <exception cref="SnapshotBuildException">A universe holds an atlas of its own, a metric (all universes are declared by the root, and are flat) or point lights.</exception>
    public static AtlasSnapshot Build(AtlasDesc desc, int maxThreads = -1) => Build(desc, maxThreads, null);

    private static AtlasSnapshot Build(AtlasDesc desc, int maxThreads, bool[]? occupied)
    {
        for (int i = 0; i < desc.Universes.Count; i++)
        {
            if (desc.Universes[i].Atlas is not null)
                throw new SnapshotBuildException($"atlas/universes/{i + 1}", $"universe {i + 1} ('{desc.Universes[i].Name}') declares universes of its own: declare every universe in the root scene's atlas");
            if (desc.Universes[i].Metric is not null)
                throw new SnapshotBuildException($"atlas/universes/{i + 1}", $"universe {i + 1} ('{desc.Universes[i].Name}') has a metric: universes of an atlas are flat; remove its 'metric'");
            // As in the root scene (SnapshotBuilder refuses them there): shadow rays would have to start at far-side surfaces.
            if (desc.Universes[i].Light.Points.Count > 0)
                throw new SnapshotBuildException($"atlas/universes/{i + 1}", $"universe {i + 1} ('{desc.Universes[i].Name}') has {desc.Universes[i].Light.Points.Count} point light(s), but an atlas scene's rays start only from the camera, "
                    + "so nothing would cast their shadows; remove its 'light.points' and light it with its directional light");
        }
        occupied ??= Enumerable.Repeat(true, 2 * desc.Wormholes.Count).ToArray();
        return new AtlasSnapshot(desc, desc.Universes.Select(u => SnapshotBuilder.Build(u, null, maxThreads)).ToArray(), occupied);
    }
}
