using System.Collections.Generic;

namespace XPrimeRay.SceneHost.Animation;

/// <summary>A scene file's <c>"animation"</c>: the shot's frames <see cref="FirstFrame"/>..<see cref="LastFrame"/>
/// (inclusive), its frame rate and the tracks that change scene values from frame to frame.</summary>
public sealed record AnimationDesc(int FirstFrame, int LastFrame, double FramesPerSecond, IReadOnlyList<AnimationTrack> Tracks);
