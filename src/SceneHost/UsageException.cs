using System;

namespace XPrimeRay.SceneHost;

/// <summary>A command-line value that cannot be used; the message says which and how to fix it.</summary>
public sealed class UsageException : Exception
{
    public UsageException(string message) : base(message) { }
}
