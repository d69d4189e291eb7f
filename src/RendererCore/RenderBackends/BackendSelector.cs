using System;

namespace XPrimeRay.RendererCore.RenderBackends;

/// <summary>Picks the backend for a mode (Compare is built from two backends, see <see cref="CompareBackend"/>).</summary>
public static class BackendSelector
{
    public static IRenderBackend Create(BackendMode mode) => mode switch
    {
        BackendMode.Legacy => new LegacyBackend(),
        BackendMode.Core => new CoreBackend(),
        BackendMode.Compare => throw new ArgumentException("Compare renders two configurations: use CompareBackend.Run.", nameof(mode)),
        _ => throw new ArgumentOutOfRangeException(nameof(mode), mode, "Unknown backend mode."),
    };

    /// <summary>Parses "legacy" or "core" (any case) with a helpful error.</summary>
    public static BackendMode Parse(string text) => text.Trim().ToLowerInvariant() switch
    {
        "legacy" => BackendMode.Legacy,
        "core" => BackendMode.Core,
        _ => throw new FormatException($"unknown backend '{text}'; use legacy or core."),
    };
}
