using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// Point stars of a sky — the celestial background's procedural field (one candidate star per cube-map cell, from a
/// hash of the cell) or a catalogue — in the sky's own frame, seen two ways. <see cref="Spots"/>: each star a Gaussian
/// spot of angular σ = <see cref="Sigma"/> (the look without footprints). <see cref="Splat"/>: each star a point of flux
/// F (the spot's integral, 2πσ² times its peak for the field) whose image the film samples around it share: a sample at
/// film point x with footprint Jacobian J (sky direction per pixel) records F·K(J⁻¹(s − d))/Ω_sky, where s is the star,
/// d the sample's end direction, Ω_sky the sky solid angle per square pixel (the camera's over μ) and K the separable
/// tent of radius one pixel. The tent's copies on the pixel grid sum to 1 at every offset, so the pixels around an image
/// record μF in total wherever the star falls within its pixel: stars neither sparkle nor lose or gain light.
/// Where a footprint spans more than <see cref="MaxFieldCells"/> cells of the field (near a horizon's edge), the sample
/// records the field's mean radiance instead, which is what the splats average to there.
/// </summary>
public sealed class PointStars
{
    /// <summary>Angular σ (radians) of a star's spot without footprints.</summary>
    public const double Sigma = 0.0012;
    /// <summary>Cube-face cells per edge for the procedural field; one candidate star per cell.</summary>
    public const int CellsPerFace = 256;
    /// <summary>Cells a footprint may span before the field's mean is used: 32 × 32 cells, ~13 stars at the default density.</summary>
    public const int MaxFieldCells = 1024;
    /// <summary>Spots are evaluated within this cosine of a star (0.045 rad ≈ 37σ, where the spot is below 1e-290 of its peak).</summary>
    private const double SpotCosine = 0.999;

    private readonly StarDesc[]? _catalogue;
    private readonly double _probability, _brightness;

    private PointStars(StarDesc[]? catalogue, double probability, double brightness)
    {
        _catalogue = catalogue; _probability = probability; _brightness = brightness;
    }

    /// <summary>The procedural field: <paramref name="density"/> expected stars per steradian (at the cells' mean solid angle), peak radiance up to <paramref name="brightness"/>.</summary>
    public static PointStars Field(double density, double brightness) =>
        new(null, Math.Min(1, density * CellSolidAngle), brightness);

    /// <summary>A catalogue of point stars (directions normalised here).</summary>
    public static PointStars Catalogue(StarDesc[] stars) =>
        new(Array.ConvertAll(stars, s => s with { Direction = s.Direction.Normalized() }), 0, 0);

    private static double CellSolidAngle => 4 * Math.PI / (6.0 * CellsPerFace * CellsPerFace);

    /// <summary>The stars as Gaussian spots at unit sky direction <paramref name="d"/>.</summary>
    public Double3 Spots(Double3 d)
    {
        if (_catalogue is { } stars)
        {
            Double3 sum = default;
            foreach (StarDesc s in stars)
            {
                double cosAngle = Double3.Dot(s.Direction, d);
                if (cosAngle < SpotCosine) continue;
                sum += s.Flux * (Math.Exp(-2 * (1 - cosAngle) / (2 * Sigma * Sigma)) / (2 * Math.PI * Sigma * Sigma));
            }
            return sum;
        }
        return FieldSpots(d);
    }

    /// <summary>The stars splatted over footprint <paramref name="f"/> of a sample whose end direction (sky frame) is unit <paramref name="d"/>.</summary>
    public Double3 Splat(Double3 d, in SkyFootprint f)
    {
        double a = Double3.Dot(f.Dx, f.Dx), b = Double3.Dot(f.Dx, f.Dy), c = Double3.Dot(f.Dy, f.Dy), det = a * c - b * b;
        if (!(det > 0) || !(f.SkySolidAngle > 0)) return _catalogue is null ? FieldMean() : Spots(d);
        var kernel = new Kernel(d, f.Dx, f.Dy, a, b, c, det, f.SkySolidAngle);
        if (_catalogue is { } stars)
        {
            // The tent's support: film offsets within ±1 pixel on each axis, at most |Dx| + |Dy| away on the sky.
            double reach = Math.Sqrt(a) + Math.Sqrt(c);
            double cosReach = reach < 1 ? Math.Cos(reach) : -1;
            Double3 sum = default;
            foreach (StarDesc s in stars)
                if (Double3.Dot(s.Direction, d) >= cosReach) sum += s.Flux * kernel.Weight(s.Direction);
            return sum;
        }
        return FieldSplat(d, in kernel);
    }

    /// <summary>Film-space tent weight of a sky point, divided by the sky solid angle per square pixel.</summary>
    private readonly struct Kernel(Double3 d, Double3 dx, Double3 dy, double a, double b, double c, double det, double skySolidAngle)
    {
        public readonly Double3 Centre = d;

        public double Weight(Double3 star)
        {
            if (Double3.Dot(star, Centre) <= 0) return 0;
            Double3 r = star - Centre;
            double rx = Double3.Dot(r, dx), ry = Double3.Dot(r, dy);
            double ox = (c * rx - b * ry) / det, oy = (a * ry - b * rx) / det;
            double wx = 1 - Math.Abs(ox), wy = 1 - Math.Abs(oy);
            return wx <= 0 || wy <= 0 ? 0 : wx * wy / skySolidAngle;
        }

        /// <summary>The four corners of the tent's support on the sky (film offsets (±1, ±1)).</summary>
        public Double3 Corner(int i) => (Centre + dx * ((i & 1) == 0 ? 1 : -1) + dy * ((i & 2) == 0 ? 1 : -1)).Normalized();
    }

    /// <summary>The field's expected radiance: stars per steradian times the mean flux (peak ⟨U⁴⟩ = 1/5 of the brightness, mean tint (1, 0.9, 1)).</summary>
    private Double3 FieldMean() =>
        new Double3(1, 0.9, 1) * (_probability / CellSolidAngle * _brightness / 5 * 2 * Math.PI * Sigma * Sigma);

    private Double3 FieldSplat(Double3 d, in Kernel kernel)
    {
        // Cells to visit: on each face a corner or the centre lies on, the box of the corners' and centre's cells, one
        // cell wider (the support's edges bulge slightly on the face between its corners).
        Span<int> lo = stackalloc int[12], hi = stackalloc int[12];
        int faces = 0;
        for (int i = -1; i < 4; i++)
        {
            CubeCell(i < 0 ? d : kernel.Corner(i), out int face, out _, out _);
            faces |= 1 << face;
        }
        long cells = 0;
        for (int face = 0; face < 6; face++)
        {
            if ((faces & (1 << face)) == 0) continue;
            double uMin = double.MaxValue, uMax = double.MinValue, vMin = double.MaxValue, vMax = double.MinValue;
            for (int i = -1; i < 4; i++)
            {
                if (!OnFace(i < 0 ? d : kernel.Corner(i), face, out double u, out double v)) { uMin = vMin = 0; uMax = vMax = 1; continue; }
                uMin = Math.Min(uMin, u); uMax = Math.Max(uMax, u); vMin = Math.Min(vMin, v); vMax = Math.Max(vMax, v);
            }
            lo[2 * face] = Math.Max(0, (int)Math.Floor(Math.Clamp(uMin, 0, 1) * CellsPerFace) - 1);
            hi[2 * face] = Math.Min(CellsPerFace - 1, (int)Math.Floor(Math.Clamp(uMax, 0, 1) * CellsPerFace) + 1);
            lo[2 * face + 1] = Math.Max(0, (int)Math.Floor(Math.Clamp(vMin, 0, 1) * CellsPerFace) - 1);
            hi[2 * face + 1] = Math.Min(CellsPerFace - 1, (int)Math.Floor(Math.Clamp(vMax, 0, 1) * CellsPerFace) + 1);
            cells += (long)(hi[2 * face] - lo[2 * face] + 1) * (hi[2 * face + 1] - lo[2 * face + 1] + 1);
        }
        if (cells > MaxFieldCells) return FieldMean();
        Double3 sum = default;
        for (int face = 0; face < 6; face++)
        {
            if ((faces & (1 << face)) == 0) continue;
            for (int v = lo[2 * face + 1]; v <= hi[2 * face + 1]; v++)
            for (int u = lo[2 * face]; u <= hi[2 * face]; u++)
            {
                if (!CellStar(face, u, v, out Double3 star, out ulong state)) continue;
                double w = kernel.Weight(star);
                if (w == 0) continue;
                sum += StarColour(ref state) * (2 * Math.PI * Sigma * Sigma * w);
            }
        }
        return sum;
    }

    private Double3 FieldSpots(Double3 d)
    {
        // Cube-map cells: stable, nearly uniform over the sphere, and hashable without trigonometry.
        CubeCell(d, out int face, out double fu, out double fv);
        int cu = (int)(fu * CellsPerFace), cv = (int)(fv * CellsPerFace);
        Double3 sum = default;
        for (int dv = -1; dv <= 1; dv++)
        for (int du = -1; du <= 1; du++)
        {
            int u = cu + du, v = cv + dv;
            if (u < 0 || v < 0 || u >= CellsPerFace || v >= CellsPerFace) continue;
            if (!CellStar(face, u, v, out Double3 star, out ulong state)) continue;
            double cosAngle = Double3.Dot(star, d);
            if (cosAngle < SpotCosine) continue;
            double angle2 = 2 * (1 - cosAngle);
            sum += StarColour(ref state) * Math.Exp(-angle2 / (2 * Sigma * Sigma));
        }
        return sum;
    }

    /// <summary>Whether cell (u, v) of <paramref name="face"/> holds a star, where, and the hash state its colour is drawn from.</summary>
    private bool CellStar(int face, int u, int v, out Double3 star, out ulong state)
    {
        state = Hashing.Mix(((ulong)face << 40) ^ ((ulong)u << 20) ^ (ulong)v);
        star = default;
        if (Hashing.NextUnit(ref state) >= _probability) return false;
        double su = (u + Hashing.NextUnit(ref state)) / CellsPerFace, sv = (v + Hashing.NextUnit(ref state)) / CellsPerFace;
        star = FaceDirection(face, su, sv);
        return true;
    }

    /// <summary>A field star's peak radiance: brightness × U⁴ (most stars faint), tinted from blue-white to orange.</summary>
    private Double3 StarColour(ref ulong state)
    {
        double mag = Math.Pow(Hashing.NextUnit(ref state), 4) * _brightness;
        double temp = Hashing.NextUnit(ref state);
        var tint = new Double3(0.8 + 0.4 * temp, 0.9, 1.2 - 0.4 * temp);
        return tint * mag;
    }

    private static void CubeCell(Double3 d, out int face, out double u, out double v)
    {
        double ax = Math.Abs(d.X), ay = Math.Abs(d.Y), az = Math.Abs(d.Z);
        double a, b, m;
        if (ax >= ay && ax >= az) { face = d.X > 0 ? 0 : 1; m = ax; a = d.Y; b = d.Z; }
        else if (ay >= az) { face = d.Y > 0 ? 2 : 3; m = ay; a = d.X; b = d.Z; }
        else { face = d.Z > 0 ? 4 : 5; m = az; a = d.X; b = d.Y; }
        u = Math.Clamp(0.5 * (a / m + 1), 0, 1 - 1e-12);
        v = Math.Clamp(0.5 * (b / m + 1), 0, 1 - 1e-12);
    }

    /// <summary>Face coordinates of <paramref name="d"/> projected onto <paramref name="face"/>'s plane; false where d points away from that face.</summary>
    private static bool OnFace(Double3 d, int face, out double u, out double v)
    {
        int axis = face >> 1;
        double m = ((face & 1) == 0 ? 1 : -1) * d[axis];
        (double a, double b) = axis switch { 0 => (d.Y, d.Z), 1 => (d.X, d.Z), _ => (d.X, d.Y) };
        u = v = 0;
        if (!(m > 1e-3)) return false;
        u = 0.5 * (a / m + 1); v = 0.5 * (b / m + 1);
        return true;
    }

    private static Double3 FaceDirection(int face, double u, double v)
    {
        double a = 2 * u - 1, b = 2 * v - 1, s = (face & 1) == 0 ? 1 : -1;
        Double3 p = (face >> 1) switch
        {
            0 => new Double3(s, a, b),
            1 => new Double3(a, s, b),
            _ => new Double3(a, b, s),
        };
        return p.Normalized();
    }
}
