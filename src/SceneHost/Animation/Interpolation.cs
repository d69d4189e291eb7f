namespace XPrimeRay.SceneHost.Animation;

/// <summary>How an animation track's value moves between its keys (docs/SCENE_FORMAT.md, "Animation").</summary>
public enum Interpolation : byte
{
    /// <summary>Each component a + (b − a)·u, u = (frame − frame_a)/(frame_b − frame_a).</summary>
    Linear,
    /// <summary>Ease in and out: a + (b − a)·(3u² − 2u³); the value stops at every key and never leaves the keys' range.</summary>
    Smooth,
    /// <summary>Holds each key's value until the next key.</summary>
    Step,
    /// <summary>
    /// A 3-vector (a position) in spherical coordinates about the track's centre with +z as the pole: radius, polar angle
    /// and azimuth each interpolate linearly, the azimuth the shorter way round. Keys on one circle give a circular path.
    /// </summary>
    Orbit,
}
