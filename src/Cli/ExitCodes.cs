namespace XPrimeRay.Cli;

/// <summary>Process exit codes (documented in README.md).</summary>
internal static class ExitCodes
{
    public const int Ok = 0;
    /// <summary>An unexpected failure inside the renderer.</summary>
    public const int InternalError = 1;
    /// <summary>Bad input: scene file, command-line value or missing file.</summary>
    public const int BadInput = 2;
    /// <summary>An output could not be written.</summary>
    public const int OutputError = 3;
    /// <summary>A strict invariant check failed (Research Mode); the outputs were still written for inspection.</summary>
    public const int InvariantFailed = 4;
    /// <summary>Validation: a case failed its tolerance, or a rerun did not reproduce its report.</summary>
    public const int ValidationFailed = 5;
    /// <summary>Interrupted (Ctrl-C); a valid partial image was written.</summary>
    public const int Interrupted = 130;
}
