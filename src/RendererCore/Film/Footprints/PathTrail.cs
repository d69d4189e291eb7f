using System.Runtime.CompilerServices;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// Where a camera sample's path came from and how it turned at each surface since (which instance, reflected or
/// refracted), so that the sample's ray bundle can follow the same path to a surface or the sky its spawned rays reach
/// (the film's surface paths push and pop turns as they spawn rays). The default value carries no origin: lookups read centres.
/// </summary>
public struct PathTrail
{
    /// <summary>Most turns a trail records; deeper surfaces are looked up at their centre.</summary>
    public const int Capacity = 8;

    /// <summary>Film point, lens point and box side of the camera sample (see <see cref="SkyFootprint.Scale"/>); a scale of 0 means no origin.</summary>
    public readonly double FilmX, FilmY, LensU, LensV, Scale;
    private Turns _turns;

    /// <summary>Turns recorded so far (the path's surfaces before the current one), or minus the turns beyond <see cref="Capacity"/> once the path ran past it.</summary>
    public int Count { get; private set; }

    public PathTrail(double filmX, double filmY, double lensU, double lensV, double scale)
    {
        FilmX = filmX; FilmY = filmY; LensU = lensU; LensV = lensV; Scale = scale;
        Count = 0;
    }

    /// <summary>Whether the bundle can follow this path: it has an origin and every turn fitted.</summary>
    public readonly bool CanFollow => Scale > 0 && Count >= 0;

    /// <summary>The <paramref name="k"/>-th turn: the instance the path met and whether it went through (refracted) or back.</summary>
    public readonly (int Instance, bool Refracted) this[int k] => (_turns[k].Instance, _turns[k].Refracted);

    /// <summary>Records a turn at <paramref name="instance"/> before its spawned ray is traced.</summary>
    public void Push(int instance, bool refracted)
    {
        if (Count < 0) { Count--; return; }
        if (Count == Capacity) { Count = -1; return; }
        _turns[Count++] = new Turn(instance, refracted);
    }

    /// <summary>Forgets the last turn once its spawned ray has been shaded.</summary>
    public void Pop()
    {
        if (Count == -1) Count = Capacity;
        else if (Count < -1) Count++;
        else Count--;
    }

    private readonly record struct Turn(int Instance, bool Refracted);

    [InlineArray(Capacity)]
    private struct Turns
    {
        private Turn _first;
    }
}
