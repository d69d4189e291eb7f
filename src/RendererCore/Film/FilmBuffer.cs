using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// A frame's linear radiance and its AOVs, row-major with row 0 at the top. AOVs describe sample 0 of
/// each pixel (the pixel-centre ray when samplesPerPixel is 1).
/// </summary>
public sealed class FilmBuffer
{
    public int Width { get; }
    public int Height { get; }
    /// <summary>Linear RGB, 3 floats per pixel: the mean over the pixel's samples.</summary>
    public float[] Radiance { get; }
    /// <summary><see cref="Transport.TerminationCode"/> per pixel.</summary>
    public byte[] Termination { get; }
    /// <summary>Path length from the camera to the hit; −1 where nothing was hit.</summary>
    public float[] HitDistance { get; }
    /// <summary>World normal at the hit, facing the ray (3 floats per pixel); 0 where nothing was hit.</summary>
    public float[] Normal { get; }
    /// <summary>Instance index of the hit; −1 where nothing was hit.</summary>
    public int[] InstanceId { get; }
    /// <summary>Integration steps taken by the ray.</summary>
    public int[] StepCount { get; }
    /// <summary>Triangle index of a mesh hit; −1 for analytic primitives and where nothing was hit.</summary>
    public int[] PrimitiveId { get; }
    /// <summary>Barycentric weights of the hit triangle's corners 1 and 2 (2 floats per pixel); 0 where no triangle was hit.</summary>
    public float[] Barycentrics { get; }
    /// <summary>
    /// g = ν_obs/ν_emit of the emitter the ray ended on (a metric scene's disk or sky; 1 for the sky of flat-space tiers);
    /// NaN where it ended on none (geometry, horizon, abandoned).
    /// </summary>
    public float[] FrequencyRatio { get; }
    /// <summary>The universe the ray ended in (<see cref="Transport.RaySeg.Universe"/>: 0 the scene's own, 1 a wormhole's far side).</summary>
    public byte[] Universe { get; }
    /// <summary>Segments refined on the true curved path for this pixel in this frame (all samples).</summary>
    public int[] RefinedSegments { get; }
    /// <summary>Curved-hit refinement telemetry of the frame.</summary>
    public RefinementCounters Refinement { get; }
    /// <summary>Rows that hold at least one sample (the valid part of a partial render).</summary>
    public int RowsDone { get; internal set; }
    /// <summary>Samples accumulated per pixel.</summary>
    public int[] SampleCount { get; }
    /// <summary>Per-pixel radiance sums in double (3 per pixel), accumulated in sample order.</summary>
    internal double[] RadianceSum { get; }
    /// <summary>
    /// Per-pixel sums of sample luminance and of its square: adaptive sampling's variance estimate, allocated by
    /// <see cref="TrackVariance"/> (empty otherwise, so a plain frame does not pay 16 bytes per pixel for them).
    /// </summary>
    internal double[] LuminanceSum { get; private set; } = [];
    internal double[] LuminanceSquares { get; private set; } = [];
    /// <summary>
    /// The mean weight of a sample under the film's reconstruction filter (<see cref="XPrimeRay.RendererCore.Sampling.FilterSampler"/>):
    /// a pixel's value is Σ wᵢLᵢ / (n × this), 1 for positive filters.
    /// </summary>
    internal double WeightMean { get; set; } = 1;

    /// <summary>
    /// The per-pixel radiance sums (3 doubles per pixel) that <see cref="Radiance"/> is the mean of. A film that received one
    /// sample holds that sample's exact radiance here, which is what a sample-range part of a split render stores so that
    /// a merge can add the samples in the one-machine order (SceneHost.Farm).
    /// </summary>
    public ReadOnlySpan<double> RadianceSums => RadianceSum;

    public FilmBuffer(int width, int height)
    {
        if (width <= 0 || height <= 0) throw new ArgumentOutOfRangeException(nameof(width), "Film size must be positive.");
        Width = width; Height = height;
        int n = width * height;
        Radiance = new float[n * 3];
        Termination = new byte[n];
        HitDistance = new float[n];
        Normal = new float[n * 3];
        InstanceId = new int[n];
        StepCount = new int[n];
        PrimitiveId = new int[n];
        Barycentrics = new float[n * 2];
        RefinedSegments = new int[n];
        FrequencyRatio = new float[n];
        Universe = new byte[n];
        Refinement = new RefinementCounters(height);
        SampleCount = new int[n];
        RadianceSum = new double[n * 3];
        Array.Fill(HitDistance, -1f);
        Array.Fill(InstanceId, -1);
        Array.Fill(PrimitiveId, -1);
        Array.Fill(FrequencyRatio, float.NaN);
    }

    /// <summary>Adds one sample's radiance, times its filter weight, to a pixel.</summary>
    internal void AddSample(int pixel, Double3 radiance, double weight = 1)
    {
        int o = pixel * 3;
        Double3 w = radiance * weight;
        RadianceSum[o] += w.X; RadianceSum[o + 1] += w.Y; RadianceSum[o + 2] += w.Z;
        if (LuminanceSum.Length > 0)
        {
            double y = Luminance(w) / WeightMean;
            LuminanceSum[pixel] += y;
            LuminanceSquares[pixel] += y * y;
        }
        SampleCount[pixel]++;
    }

    /// <summary>Starts keeping per-pixel luminance sums (before the first sample; idempotent).</summary>
    internal void TrackVariance()
    {
        if (LuminanceSum.Length > 0) return;
        LuminanceSum = new double[Width * Height];
        LuminanceSquares = new double[Width * Height];
    }

    /// <summary>Rec. 709 luminance of linear RGB.</summary>
    internal static double Luminance(Double3 rgb) => 0.2126 * rgb.X + 0.7152 * rgb.Y + 0.0722 * rgb.Z;

    /// <summary>Recomputes <see cref="Radiance"/> (the per-pixel mean) for a row.</summary>
    internal void ResolveRow(int y)
    {
        for (int x = 0, p = y * Width; x < Width; x++, p++)
        {
            int n = SampleCount[p];
            if (n == 0) continue;
            int o = p * 3;
            double norm = n * WeightMean;
            Radiance[o] = (float)(RadianceSum[o] / norm);
            Radiance[o + 1] = (float)(RadianceSum[o + 1] / norm);
            Radiance[o + 2] = (float)(RadianceSum[o + 2] / norm);
        }
    }
}
