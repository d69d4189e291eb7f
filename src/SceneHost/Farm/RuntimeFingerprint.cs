using System;
using System.Collections.Generic;
using System.Numerics;
using System.Runtime.InteropServices;
using Arm = System.Runtime.Intrinsics.Arm;
using X86 = System.Runtime.Intrinsics.X86;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// What about the machine can change a render's floating-point results: the OS family and architecture, the .NET runtime
/// (its JIT chooses instructions), the C library (System.Math's sin, exp, pow… come from its libm) and the instruction-set
/// extensions the JIT may use (FMA fuses a·b + c with one rounding; vector widths change reduction shapes). Parts whose
/// fingerprints differ are refused by the merge, because their pixels need not equal what one machine would compute.
/// </summary>
public sealed record RuntimeFingerprint
{
    public required string Os { get; init; }
    public required string Architecture { get; init; }
    public required string Dotnet { get; init; }
    public required string Libc { get; init; }
    public required string CpuFeatures { get; init; }
    /// <summary>Kernel and distribution, for the record only (a kernel update does not change user-space arithmetic).</summary>
    public string? OsDescription { get; init; }

    /// <summary>The fields a merge compares, with the names its messages use.</summary>
    public IEnumerable<(string Field, string Value)> Compared()
    {
        yield return ("runtime.os", Os);
        yield return ("runtime.architecture", Architecture);
        yield return ("runtime.dotnet", Dotnet);
        yield return ("runtime.libc", Libc);
        yield return ("runtime.cpuFeatures", CpuFeatures);
    }

    /// <summary>This process's fingerprint.</summary>
    public static RuntimeFingerprint Current { get; } = new()
    {
        Os = OperatingSystem.IsLinux() ? "linux" : OperatingSystem.IsWindows() ? "windows" : OperatingSystem.IsMacOS() ? "macos" : RuntimeInformation.OSDescription,
        Architecture = RuntimeInformation.ProcessArchitecture.ToString().ToLowerInvariant(),
        Dotnet = RuntimeInformation.FrameworkDescription,
        Libc = LibcVersion(),
        CpuFeatures = Features(),
        OsDescription = RuntimeInformation.OSDescription,
    };

    private static string Features()
    {
        var list = new List<string>();
        void Add(bool supported, string name) { if (supported) list.Add(name); }
        Add(X86.Sse41.IsSupported, "sse4.1"); Add(X86.Avx.IsSupported, "avx"); Add(X86.Avx2.IsSupported, "avx2");
        Add(X86.Fma.IsSupported, "fma"); Add(X86.Avx512F.IsSupported, "avx512f");
        Add(Arm.AdvSimd.IsSupported, "advsimd"); Add(Arm.AdvSimd.Arm64.IsSupported, "advsimd64");
        list.Add($"vector{Vector<byte>.Count * 8}");
        return string.Join(",", list);
    }

    private static string LibcVersion()
    {
        if (!OperatingSystem.IsLinux()) return "system";
        try { return "glibc " + Marshal.PtrToStringAnsi(GnuGetLibcVersion()); }
        catch (Exception e) when (e is DllNotFoundException or EntryPointNotFoundException) { return "not glibc"; }
    }

    [DllImport("libc", EntryPoint = "gnu_get_libc_version")]
    private static extern IntPtr GnuGetLibcVersion();
}
