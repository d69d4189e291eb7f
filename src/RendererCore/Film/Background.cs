using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film.Footprints;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// Radiance seen along an escaping ray's final direction, at that direction alone or averaged over a ray's sky
/// footprint (<see cref="SkyFootprint"/>): equirect images through their pyramid, and stars — the celestial field's and
/// a star catalogue's — as point sources splatted with their lensing magnification (<see cref="PointStars"/>).
/// </summary>
public sealed class Background
{
    /// <summary>Half width (degrees) of the celestial grid's lines.</summary>
    private const double GridHalfWidthDegrees = 0.12;
    /// <summary>
    /// Largest |RᵀR − I| entry (and |det R − 1|) accepted as a rotation. Euler-angle products carry ~1e-16 of rounding;
    /// 1e-9 accepts any product of a few rotations yet rejects a scaled or sheared matrix, which would stretch the
    /// unit direction the lookups below assume.
    /// </summary>
    private const double RotationTolerance = 1e-9;

    private readonly BackgroundDesc _desc;
    private readonly Affine3 _worldFromSky;
    /// <summary>False for the identity: the lookup then skips the rotation, so an unrotated sky is bit-identical to one without the field.</summary>
    private readonly bool _rotated;
    private readonly PointStars? _stars;
    private MipChain? _pyramid;

    /// <exception cref="ArgumentException"><see cref="BackgroundDesc.WorldFromSky"/> is not a proper rotation without translation.</exception>
    public Background(BackgroundDesc desc)
    {
        _desc = desc;
        _worldFromSky = desc.WorldFromSky;
        if (RotationProblem(_worldFromSky) is { } problem) throw new ArgumentException(problem, nameof(desc));
        _rotated = !IsIdentity(_worldFromSky);
        if (desc.Kind == BackgroundKind.Stars) _stars = PointStars.Catalogue(desc.Stars ?? []);
        else if (desc.Kind == BackgroundKind.Celestial && desc.StarDensity > 0 && desc.StarBrightness > 0)
            _stars = PointStars.Field(desc.StarDensity, desc.StarBrightness);
    }

    /// <summary>
    /// Whether a footprint changes what this sky shows (an equirect image, point stars, the celestial grid), so a
    /// renderer needs to trace a ray bundle for it; false for solid and gradient skies.
    /// </summary>
    public bool UsesFootprint => _stars is not null || (_desc.Kind == BackgroundKind.Equirect && _desc.ImagePixels is not null)
        || (_desc.Kind == BackgroundKind.Celestial && _desc.GridSpacingDegrees > 0);

    /// <summary>
    /// Radiance along <paramref name="direction"/> averaged over <paramref name="footprint"/> (the direction's own
    /// radiance without one): an equirect image is read over the footprint's box, the celestial grid's lines are averaged
    /// across it, and stars are point sources whose flux is shared among the film samples around their image with μ
    /// taken from the footprint.
    /// </summary>
    public Double3 Radiance(Double3 direction, in SkyFootprint footprint)
    {
        if (!footprint.IsValid || !UsesFootprint) return Radiance(direction);
        Double3 d = direction.Normalized();
        SkyFootprint f = _rotated ? footprint.Rotated(in _worldFromSky) : footprint;
        if (_rotated) d = _worldFromSky.TransposeTransformVector(d);
        Double3 c = _desc.Kind switch
        {
            BackgroundKind.Equirect => FilteredEquirect(d, in f),
            BackgroundKind.Stars => _desc.Color + _stars!.Splat(d, in f),
            _ => CelestialGrid(d, in f) + (_stars is null ? default : _stars.Splat(d, in f)),
        };
        return c * _desc.Intensity;
    }

    /// <summary>Radiance along the world direction <paramref name="direction"/> (any length), looked up in the sky's own frame.</summary>
    public Double3 Radiance(Double3 direction)
    {
        Double3 d = direction.Normalized();
        // Rᵀ is R⁻¹ for a rotation: world direction → the sky's frame.
        if (_rotated) d = _worldFromSky.TransposeTransformVector(d);
        Double3 c = _desc.Kind switch
        {
            BackgroundKind.Solid => _desc.Color,
            BackgroundKind.Gradient => Gradient(d),
            BackgroundKind.Equirect => Equirect(d),
            BackgroundKind.Stars => _desc.Color + _stars!.Spots(d),
            _ => Celestial(d),
        };
        return c * _desc.Intensity;
    }

    private static string? RotationProblem(in Affine3 r)
    {
        Double3 c0 = r.Column(0), c1 = r.Column(1), c2 = r.Column(2);
        double worst = Math.Max(Math.Max(Math.Abs(Double3.Dot(c0, c0) - 1), Math.Abs(Double3.Dot(c1, c1) - 1)), Math.Abs(Double3.Dot(c2, c2) - 1));
        worst = Math.Max(worst, Math.Max(Math.Abs(Double3.Dot(c0, c1)), Math.Max(Math.Abs(Double3.Dot(c0, c2)), Math.Abs(Double3.Dot(c1, c2)))));
        if (!(worst <= RotationTolerance) || !(Math.Abs(r.Determinant() - 1) <= RotationTolerance))
            return "BackgroundDesc.WorldFromSky must be a rotation (orthonormal, determinant +1), " +
                FormattableString.Invariant($"but its columns deviate from orthonormal by {worst:G3} and its determinant is {r.Determinant():G6}.");
        return r.T != Double3.Zero ? $"BackgroundDesc.WorldFromSky must have no translation (a sky has no position) but has {r.T}." : null;
    }

    private static bool IsIdentity(in Affine3 r) =>
        r.M00 == 1 && r.M11 == 1 && r.M22 == 1 && r.M01 == 0 && r.M02 == 0 && r.M10 == 0 && r.M12 == 0 && r.M20 == 0 && r.M21 == 0;

    private Double3 Gradient(Double3 d)
    {
        double t = d.Y;
        return t >= 0 ? Double3.Lerp(_desc.Color, _desc.Top, t) : Double3.Lerp(_desc.Color, _desc.Bottom, -t);
    }

    private Double3 Celestial(Double3 d) => CelestialGrid(d) + Stars(d);

    /// <summary>The celestial sky without its stars: the base colour and the latitude/longitude grid.</summary>
    private Double3 CelestialGrid(Double3 d)
    {
        Double3 c = _desc.Color;
        if (_desc.GridSpacingDegrees > 0)
        {
            double lat = Math.Asin(Math.Clamp(d.Y, -1, 1)) * 180 / Math.PI;
            double lon = Math.Atan2(d.X, -d.Z) * 180 / Math.PI;
            double sp = _desc.GridSpacingDegrees;
            double dLat = Math.Abs(lat - sp * Math.Round(lat / sp));
            // Meridian distance shrinks with cos(lat); measure it as an angle on the sphere.
            double dLon = Math.Abs(lon - sp * Math.Round(lon / sp)) * Math.Cos(lat * Math.PI / 180);
            double w = Math.Max(Line(dLat), Math.Abs(lat) < 89 ? Line(dLon) : 0);
            c = Double3.Lerp(c, _desc.GridColor, w);
        }
        return c;
    }

    private static double Line(double distanceDegrees)
    {
        double x = distanceDegrees / GridHalfWidthDegrees;
        return x >= 1 ? 0 : 1 - x * x;
    }

    /// <summary>
    /// The grid averaged over a footprint: each family of lines has the profile 1 − (x/w)² (zero beyond the half width
    /// w) across it, and the footprint box ±½·s·(Dx, Dy) projects onto the lines' normal n (north for parallels, east for
    /// meridians) as the sum of two boxes of widths s|Dx·n| and s|Dy·n|, over which the profile's mean has a closed form
    /// (its second antiderivative at the four corners), summed over the neighbouring lines the footprint reaches; the two
    /// families combine by the larger weight, as the point lookup does.
    /// </summary>
    private Double3 CelestialGrid(Double3 d, in SkyFootprint f)
    {
        Double3 c = _desc.Color;
        if (!(_desc.GridSpacingDegrees > 0)) return c;
        double latR = Math.Asin(Math.Clamp(d.Y, -1, 1)), lonR = Math.Atan2(d.X, -d.Z);
        double lat = latR * 180 / Math.PI, lon = lonR * 180 / Math.PI, cosLat = Math.Cos(latR), sp = _desc.GridSpacingDegrees;
        var east = new Double3(Math.Cos(lonR), 0, Math.Sin(lonR));
        var north = new Double3(-Math.Sin(latR) * Math.Sin(lonR), cosLat, Math.Sin(latR) * Math.Cos(lonR));
        double toDegrees = f.Scale * 180 / Math.PI;
        double wLat = FilteredLines(lat - sp * Math.Round(lat / sp), toDegrees * Math.Abs(Double3.Dot(f.Dx, north)), toDegrees * Math.Abs(Double3.Dot(f.Dy, north)), sp);
        // Meridians: offsets measured as angles on the sphere (longitude × cos latitude), their spacing shrinking alike.
        double wLon = Math.Abs(lat) < 89
            ? FilteredLines((lon - sp * Math.Round(lon / sp)) * cosLat, toDegrees * Math.Abs(Double3.Dot(f.Dx, east)), toDegrees * Math.Abs(Double3.Dot(f.Dy, east)), sp * cosLat)
            : 0;
        return Double3.Lerp(c, _desc.GridColor, Math.Max(wLat, wLon));
    }

    /// <summary>
    /// Mean of the line profile at offset + u + v, u and v uniform over widths <paramref name="a"/> and <paramref name="b"/>
    /// (degrees), for lines every <paramref name="spacing"/> degrees.
    /// </summary>
    private static double FilteredLines(double offset, double a, double b, double spacing)
    {
        const double w = GridHalfWidthDegrees, tiny = 1e-6 * w;
        if (a < b) (a, b) = (b, a);
        if (!(a > tiny)) return Line(Math.Abs(offset));
        // Past a few spacings the mean is the lines' coverage: each contributes 4w/3 of profile per spacing.
        if (!(a + b < 8 * spacing) || !(spacing > 2 * w)) return Math.Min(1, 4 * w / (3 * spacing));
        double reach = (a + b) / 2 + w, sum = 0;
        for (long k = (long)Math.Floor((offset - reach) / spacing); k <= (long)Math.Ceiling((offset + reach) / spacing); k++)
        {
            double x = offset - k * spacing;
            sum += b > tiny
                ? (G(x + (a + b) / 2) - G(x + (a - b) / 2) - G(x - (a - b) / 2) + G(x - (a + b) / 2)) / (a * b)
                : (F(x + a / 2) - F(x - a / 2)) / a;
        }
        return Math.Clamp(sum, 0, 1);

        // F: ∫ from −∞ to x of one line's profile; G: ∫ of F.
        static double F(double x) => x <= -w ? 0 : x >= w ? 4 * w / 3 : x + w - (x * x * x + w * w * w) / (3 * w * w);
        static double G(double x)
        {
            if (x <= -w) return 0;
            if (x >= w) return 4 * w * w / 3 + 4 * w / 3 * (x - w);
            double t = x + w;
            return t * t / 2 - (x * x * x * x / 4 - w * w * w * w / 4 + w * w * w * t) / (3 * w * w);
        }
    }

    private Double3 Stars(Double3 d) => _stars is null ? default : _stars.Spots(d);

    /// <summary>
    /// The equirect image over the footprint's box: its axes, taken onto longitude (÷ cos latitude) and latitude, in
    /// texels. Near a pole the longitude axis grows without bound and the pyramid's anisotropy cap blurs it instead.
    /// </summary>
    private Double3 FilteredEquirect(Double3 d, in SkyFootprint f)
    {
        float[]? px = _desc.ImagePixels;
        int w = _desc.ImageWidth, h = _desc.ImageHeight;
        if (px is null || w <= 0 || h <= 0) return _desc.Color;
        MipChain mips = _pyramid ?? System.Threading.Interlocked.CompareExchange(ref _pyramid, new MipChain(px, w, h, wrapY: false), null) ?? _pyramid!;
        double lon = Math.Atan2(d.X, -d.Z), lat = Math.Asin(Math.Clamp(d.Y, -1, 1));
        double cosLat = Math.Max(Math.Cos(lat), 1e-9);
        var east = new Double3(Math.Cos(lon), 0, Math.Sin(lon));
        var north = new Double3(-Math.Sin(lat) * Math.Sin(lon), Math.Cos(lat), Math.Sin(lat) * Math.Cos(lon));
        double perLon = w / (2 * Math.PI) / cosLat, perLat = -h / Math.PI, s = f.Scale;
        return mips.Sample((lon / (2 * Math.PI) + 0.5) * w, (0.5 - lat / Math.PI) * h,
            s * Double3.Dot(f.Dx, east) * perLon, s * Double3.Dot(f.Dx, north) * perLat,
            s * Double3.Dot(f.Dy, east) * perLon, s * Double3.Dot(f.Dy, north) * perLat);
    }

    private Double3 Equirect(Double3 d)
    {
        float[]? px = _desc.ImagePixels;
        int w = _desc.ImageWidth, h = _desc.ImageHeight;
        if (px is null || w <= 0 || h <= 0) return _desc.Color;
        double lon = Math.Atan2(d.X, -d.Z);
        double lat = Math.Asin(Math.Clamp(d.Y, -1, 1));
        double fx = (lon / (2 * Math.PI) + 0.5) * w - 0.5;
        double fy = (0.5 - lat / Math.PI) * h - 0.5;
        fx -= Math.Floor(fx / w) * w;
        fy = Math.Clamp(fy, 0, h - 1);
        int x0 = (int)fx % w, y0 = (int)fy, x1 = (x0 + 1) % w, y1 = Math.Min(y0 + 1, h - 1);
        double tx = fx - Math.Floor(fx), ty = fy - y0;
        Double3 Px(int x, int y) { int o = (y * w + x) * 3; return new Double3(px[o], px[o + 1], px[o + 2]); }
        return Double3.Lerp(Double3.Lerp(Px(x0, y0), Px(x1, y0), tx), Double3.Lerp(Px(x0, y1), Px(x1, y1), tx), ty);
    }
}
