using System;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// PNG scanline filters (None, Sub, Up, Average, Paeth) and the usual choice heuristic:
/// per row, the filter whose output has the smallest sum of absolute values read as signed bytes.
/// </summary>
internal static class PngRowFilter
{
    public const byte None = 0, Sub = 1, Up = 2, Average = 3, Paeth = 4;

    /// <summary>Writes the filter-type byte followed by the filtered row into <paramref name="output"/> (length row+1).</summary>
    public static void FilterBest(ReadOnlySpan<byte> row, ReadOnlySpan<byte> above, int bytesPerPixel, Span<byte> output)
    {
        Span<byte> candidate = output.Slice(1);
        byte bestType = None;
        long bestScore = long.MaxValue;
        // Try each filter; keep the winner's bytes by re-running it at the end (cheaper than a second buffer copy per try).
        for (byte type = None; type <= Paeth; type++)
        {
            Apply(type, row, above, bytesPerPixel, candidate);
            long score = Score(candidate);
            if (score < bestScore)
            {
                bestScore = score;
                bestType = type;
            }
        }
        Apply(bestType, row, above, bytesPerPixel, candidate);
        output[0] = bestType;
    }

    /// <summary>Applies one filter type to <paramref name="row"/>, given the unfiltered previous row.</summary>
    public static void Apply(byte type, ReadOnlySpan<byte> row, ReadOnlySpan<byte> above, int bpp, Span<byte> output)
    {
        // One loop per type (the first pixel, whose left and up-left are 0, apart): a switch per byte cost more than the filters.
        int n = row.Length, head = Math.Min(bpp, n);
        output = output[..n];
        above = above[..n];
        switch (type)
        {
            case None:
                row.CopyTo(output);
                break;
            case Sub:
                row[..head].CopyTo(output);
                for (int i = head; i < n; i++) output[i] = unchecked((byte)(row[i] - row[i - bpp]));
                break;
            case Up:
                for (int i = 0; i < n; i++) output[i] = unchecked((byte)(row[i] - above[i]));
                break;
            case Average:
                for (int i = 0; i < head; i++) output[i] = unchecked((byte)(row[i] - (above[i] >> 1)));
                for (int i = head; i < n; i++) output[i] = unchecked((byte)(row[i] - ((row[i - bpp] + above[i]) >> 1)));
                break;
            case Paeth:
                // With left = up-left = 0 the predictor is always up.
                for (int i = 0; i < head; i++) output[i] = unchecked((byte)(row[i] - above[i]));
                for (int i = head; i < n; i++) output[i] = unchecked((byte)(row[i] - PaethPredictor(row[i - bpp], above[i], above[i - bpp])));
                break;
            default:
                throw new ArgumentOutOfRangeException(nameof(type));
        }
    }

    /// <summary>The PNG Paeth predictor: whichever of left, up, up-left is closest to left+up-upLeft (ties in that order).</summary>
    public static int PaethPredictor(int a, int b, int c)
    {
        int p = a + b - c;
        int pa = Math.Abs(p - a), pb = Math.Abs(p - b), pc = Math.Abs(p - c);
        if (pa <= pb && pa <= pc) return a;
        return pb <= pc ? b : c;
    }

    private static long Score(ReadOnlySpan<byte> filtered)
    {
        long sum = 0;
        foreach (byte b in filtered)
            sum += Math.Abs((int)(sbyte)b);
        return sum;
    }
}
