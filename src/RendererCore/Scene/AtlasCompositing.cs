namespace XPrimeRay.RendererCore.Scene;

/// <summary>How a scene of several universes colours the rays that pass a wormhole throat (charter §15.4).</summary>
public enum AtlasCompositing
{
    /// <summary>Every ray is followed through the throat and on in the far universe, as far as it goes (exact).</summary>
    PerRay,
    /// <summary>
    /// Each far mouth's universe is rendered once into an all-sky film seen from the mouth's centre; a ray that passes a
    /// throat takes its colour from that film in the direction it leaves the far mouth (a preview: the far side's
    /// parallax across the mouth's width is lost).
    /// </summary>
    Film,
}

/// <summary>How a ray crosses a wormhole mouth's ball.</summary>
public enum AtlasPassage
{
    /// <summary>A null geodesic of the wormhole's chart, integrated (DOPRI5 at the atlas tolerance), segment by segment.</summary>
    Integrated,
    /// <summary>
    /// From a table of the passage by impact parameter, built once per wormhole by integrating a few hundred rays (the
    /// wormhole is spherically symmetric) and refined until its check rays agree with the integrated passage to 1e-6 of
    /// the swept azimuth: O(1) per visit; in a ball an object reaches into, the path is handed on as two bounded chords
    /// that curved-hit refinement re-integrates where they could touch a surface.
    /// </summary>
    Tabled,
}
