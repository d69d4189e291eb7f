using System;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// An output file could not be written (or would not be writable). The message is meant
/// to be shown to the user as is: it names the path and the reason.
/// </summary>
public sealed class OutputException : Exception
{
    public OutputException(string message) : base(message) { }

    public OutputException(string message, Exception inner) : base(message, inner) { }
}
