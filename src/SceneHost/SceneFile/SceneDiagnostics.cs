using System.Collections.Generic;
using System.Linq;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Collects every error of one load so the author sees them all at once.</summary>
internal sealed class SceneDiagnostics
{
    private readonly List<SceneFileError> _errors = [];

    public SceneDiagnostics(string file) { File = file; }

    public string File { get; }
    public IReadOnlyList<SceneFileError> Errors => _errors;
    public bool HasErrors => _errors.Count > 0;

    public void Error(JsonNode at, string problem, string fix) => Error(at.Line, at.Column, at.Path, problem, fix);

    public void Error(int line, int column, string path, string problem, string fix) =>
        _errors.Add(new SceneFileError(File, line, column, path, problem, fix));

    public void ThrowIfAny()
    {
        // Sections are checked in dependency order (materials before objects); authors read top to bottom.
        if (_errors.Count > 0) throw new SceneFileException(_errors.OrderBy(e => e.Line).ThenBy(e => e.Column).ToArray());
    }
}
