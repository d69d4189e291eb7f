using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>Materials as struct-of-arrays (linear RGB).</summary>
public sealed class MaterialTable
{
    public int Count => BaseColor.Length;
    public string[] Names { get; init; } = [];
    public Double3[] BaseColor { get; init; } = [];
    public Double3[] Emission { get; init; } = [];
    public bool[] HasChecker { get; init; } = [];
    public Double3[] CheckerColor { get; init; } = [];
    public double[] CheckerScale { get; init; } = [];
}
