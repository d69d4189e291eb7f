using System;
using System.Collections.Generic;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// A scene file could not be loaded. <see cref="Exception.Message"/> lists every error found, one per line,
/// each formatted <c>file:line:column: error: what at $.path — how to fix</c>; the location properties
/// describe the first.
/// </summary>
public sealed class SceneFileException : Exception
{
    public SceneFileException(IReadOnlyList<SceneFileError> errors)
        : base(errors.Count > 0 ? string.Join(Environment.NewLine, errors) : "scene file error")
    {
        if (errors.Count == 0) throw new ArgumentException("At least one error is required.", nameof(errors));
        Errors = errors;
    }

    /// <summary>All errors found, in file order (by line, then column).</summary>
    public IReadOnlyList<SceneFileError> Errors { get; }

    public string File => Errors[0].File;
    public int Line => Errors[0].Line;
    public int Column => Errors[0].Column;
    public string JsonPath => Errors[0].JsonPath;
}
