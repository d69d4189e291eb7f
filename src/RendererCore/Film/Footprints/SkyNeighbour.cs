using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// Where the camera ray of an adjacent pixel escaped, kept so that a sky sample's ray bundle need not trace that ray
/// again. At one sample per pixel a sky bundle's neighbours are one pixel away (<see cref="RayBundle.SkyOffsetFor"/>),
/// and with a camera that needs no lens sample the x neighbour on the left starts where pixel px − 1's ray started,
/// (px + ½ − 1, y), and the y neighbour below where pixel (px, py + 1)'s did. That ray went through the same transport;
/// a bundle neighbour runs it with no geometry (<see cref="RayBundle"/>), and a camera ray that escaped met none, so its
/// end is the neighbour's bit for bit. Only escaped rays are kept: where the pixel's ray met a surface, stopped or was
/// not traced, the bundle traces the neighbour as before. The image is therefore the same with or without these, at any
/// thread count or band split.
/// </summary>
public readonly struct SkyNeighbour
{
    private readonly bool _escaped;
    private readonly int _row, _column, _universe;
    private readonly Double3 _end;

    private SkyNeighbour(int row, int column, Double3 end, int universe)
    {
        _escaped = true; _row = row; _column = column; _universe = universe; _end = end;
    }

    /// <summary>Pixel (<paramref name="column"/>, <paramref name="row"/>)'s camera ray escaped along <paramref name="end"/> into <paramref name="universe"/>.</summary>
    public static SkyNeighbour Escaped(int row, int column, Double3 end, int universe) => new(row, column, end.Normalized(), universe);

    /// <summary>
    /// Whether this is the escaped ray of pixel (<paramref name="column"/>, <paramref name="row"/>), and then its unit end
    /// direction and universe (what a traced neighbour would report).
    /// </summary>
    public bool IsPixel(int row, int column, out Double3 end, out int universe)
    {
        end = _end; universe = _universe;
        return _escaped && _row == row && _column == column;
    }
}
