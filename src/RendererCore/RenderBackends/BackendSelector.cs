using System;

namespace XPrimeRay.RendererCore.RenderBackends;

/// <summary>Picks the backend for a mode (Compare is built from two backends, see <see cref="CompareBackend"/>).</summary>
public static class BackendSelector
{
    private static Func<IRenderBackend>? _gpu;

    /// <summary>
    /// Makes <see cref="BackendMode.Gpu"/> available: the program that links a GPU backend (the CLI links
    /// XPrimeRay.GpuBackend) registers its factory once at start-up.
    /// </summary>
    public static void Register(BackendMode mode, Func<IRenderBackend> factory)
    {
        if (mode != BackendMode.Gpu) throw new ArgumentException("only the gpu backend is registered from outside RendererCore", nameof(mode));
        _gpu = factory ?? throw new ArgumentNullException(nameof(factory));
    }

    public static IRenderBackend Create(BackendMode mode) => mode switch
    {
        BackendMode.Legacy => new LegacyBackend(),
        BackendMode.Core => new CoreBackend(),
        BackendMode.Gpu => _gpu?.Invoke() ?? throw new NotSupportedException(
            "the gpu backend is not linked into this program (it lives in XPrimeRay.GpuBackend); use the xprimeray CLI, or --backend core"),
        BackendMode.Compare => throw new ArgumentException("Compare renders two configurations: use CompareBackend.Run.", nameof(mode)),
        _ => throw new ArgumentOutOfRangeException(nameof(mode), mode, "Unknown backend mode."),
    };

    /// <summary>Parses "legacy", "core" or "gpu" (any case) with a helpful error.</summary>
    public static BackendMode Parse(string text) => text.Trim().ToLowerInvariant() switch
    {
        "legacy" => BackendMode.Legacy,
        "core" => BackendMode.Core,
        "gpu" => BackendMode.Gpu,
        _ => throw new FormatException($"unknown backend '{text}'; use legacy, core or gpu."),
    };
}
