using System.Collections.Generic;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// One output file of a frame that a frames part wrote: its role (<c>png</c>, <c>linear</c>, <c>aov:NAME</c>), its path
/// relative to the manifest's folder, its length and SHA-256, so a merge or a re-run can tell it is still the one rendered.
/// </summary>
public sealed record FrameFile(string Role, string Path, long Bytes, string Sha256)
{
    public const string PngRole = "png", LinearRole = "linear", AovRolePrefix = "aov:";
}

/// <summary>The files of one frame of a frames part.</summary>
public sealed record FrameOutputs(int Frame, List<FrameFile> Files);
