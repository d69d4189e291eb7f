using System;

namespace XPrimeRay.RendererCore.Config;

/// <summary>A setting that would break the promise of the requested tier; the message says which and how to fix it.</summary>
public sealed class ConfigRefusedException : Exception
{
    public ConfigRefusedException(string message) : base(message) { }
}
