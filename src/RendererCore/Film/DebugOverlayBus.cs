using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>One recorded ray: its pixel, its whole segment chain and its hit (if any).</summary>
public sealed record DebugRay(int X, int Y, IReadOnlyList<RaySeg> Chain, bool Hit, Double3 HitPosition, Double3 HitNormal);

/// <summary>
/// Collects ray bundles and hit normals for chosen pixels during a render (charter §12), for overlays and
/// polyline export. Only watched pixels are copied, so an idle bus costs one hash lookup per pixel.
/// </summary>
public sealed class DebugOverlayBus
{
    private readonly HashSet<(int, int)> _watched;
    private readonly object _gate = new();
    private readonly List<DebugRay> _rays = new();

    public DebugOverlayBus(IEnumerable<(int X, int Y)> pixels) { _watched = new HashSet<(int, int)>(pixels); }

    /// <summary>Recorded rays, sorted by pixel (row, then column) so exports are deterministic.</summary>
    public IReadOnlyList<DebugRay> Rays
    {
        get
        {
            lock (_gate)
            {
                var copy = new List<DebugRay>(_rays);
                copy.Sort((a, b) => a.Y != b.Y ? a.Y.CompareTo(b.Y) : a.X.CompareTo(b.X));
                return copy;
            }
        }
    }

    /// <summary>Whether pixel (x, y) is recorded (a renderer that streams chains collects only these).</summary>
    public bool Watches(int x, int y) => _watched.Contains((x, y));

    /// <summary>Records the chain of pixel (x, y) if it is watched; a hit cuts the last segment at the hit point.</summary>
    public void Offer(int x, int y, ReadOnlySpan<RaySeg> chain, bool hit, Double3 hitPosition, Double3 hitNormal)
    {
        if (!_watched.Contains((x, y))) return;
        RaySeg[] copy = chain.ToArray();
        if (hit && copy.Length > 0) copy[^1].B = hitPosition;
        var ray = new DebugRay(x, y, copy, hit, hitPosition, hitNormal);
        lock (_gate) _rays.Add(ray);
    }
}
