namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>A range a scene-file number must lie in.</summary>
internal enum NumberRule : byte { Any, Positive, NonNegative, NonZero, AtLeastOne }
