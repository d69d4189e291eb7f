using System;
using System.Collections.Generic;
using System.Linq;
using System.Security.Cryptography;
using System.Text;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Config;

/// <summary>
/// The configuration a render actually uses, after every merge. <see cref="Values"/> is a flat map of
/// canonical key → value strings (invariant culture, round-trip numbers); <see cref="Hash"/> is the SHA-256
/// of its lines in ordinal key order, so it does not depend on key order, platform or thread count (threads
/// are not part of it: results do not depend on them) and changes whenever any effective value changes.
/// </summary>
public sealed record EffectiveConfig
{
    /// <summary>The scene with every film and ray-march override applied.</summary>
    public required SceneDescription Scene { get; init; }
    public required IReadOnlyDictionary<string, string> Values { get; init; }
    public required IntegratorTier Tier { get; init; }
    public required bool DeterministicMode { get; init; }
    public required bool ConstraintProjection { get; init; }
    public required int RowsPerBand { get; init; }
    public required int MaxSegmentsPerRay { get; init; }
    public double? TimeBudgetSeconds { get; init; }
    public required bool StrictInvariants { get; init; }

    /// <summary>First 16 hex digits of the SHA-256 of the canonical lines.</summary>
    public string Hash => ComputeHash(Values);

    /// <summary>The canonical text that is hashed: "key=value" lines in ordinal key order.</summary>
    public string CanonicalText => Canonical(Values);

    /// <summary>The integrator that ran: the metric's for a metric scene, none (AnalyticBend) for the analytic-bend preview.</summary>
    public string Integrator => Values.TryGetValue("metric.integrator", out string? m) ? m
        : Values.TryGetValue("raymarch.integrator", out string? r) ? r : "AnalyticBend";

    /// <summary>The local-error tolerance that governed the rays ("none" where no adaptive integration ran).</summary>
    public string Tolerance => Values.TryGetValue("metric.tolerance", out string? m) ? m
        : Values.TryGetValue("raymarch.tolerance", out string? r) ? r : "none";

    /// <summary>One-line banner for logs: what actually ran.</summary>
    public string Banner => $"xPRIMEray effective config {Hash}: preset={Values["research.preset"]} tier={Tier} deterministic={(DeterministicMode ? "on" : "off")} " +
        $"{(Values.TryGetValue("metric.type", out string? metric) ? $"metric={metric} " : "")}" +
        $"{(Values.TryGetValue("atlas.compositing", out string? throats) ? $"throats={throats.Replace(' ', '-')}/{Values["atlas.passage"].Split(' ')[0]} " : "")}integrator={Integrator} tol={Tolerance} spp={Values["film.spp"]} seed={Values["film.seed"]}";

    public static string Canonical(IReadOnlyDictionary<string, string> values)
    {
        var sb = new StringBuilder();
        foreach (string? key in values.Keys.OrderBy(k => k, StringComparer.Ordinal)) sb.Append(key).Append('=').Append(values[key]).Append('\n');
        return sb.ToString();
    }

    public static string ComputeHash(IReadOnlyDictionary<string, string> values) =>
        Convert.ToHexString(SHA256.HashData(Encoding.UTF8.GetBytes(Canonical(values))))[..16].ToLowerInvariant();
}
