namespace XPrimeRay.SceneHost.Animation;

/// <summary>The value (one number, or the components of a vector) a track takes at a whole frame number.</summary>
public sealed record Keyframe(int Frame, double[] Value);
