using System;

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
    /// <summary>Rows completed so far (progressive and partial renders).</summary>
    public int RowsDone { get; internal set; }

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
        Array.Fill(HitDistance, -1f);
        Array.Fill(InstanceId, -1);
    }
}
