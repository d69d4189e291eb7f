using System;
using XPrimeRay.RendererCore.Sampling;

namespace XPrimeRay.RendererCore.Sampling;

/// <summary>
/// Draws sub-pixel offsets with density ∝ |f₁(x)| |f₁(y)| for a <see cref="PixelFilter"/> and gives each the weight
/// sign(f(x, y)) / E[sign], so that the mean of weight × radiance over a pixel's samples is an unbiased estimate of
/// ∫ f L / ∫ f (the filtered pixel) with no division by a random weight sum (which a negative-lobed filter can bring near
/// zero at low sample counts). The box is sampled exactly; the others by inverting a tabulated CDF of |f₁|
/// (<see cref="Bins"/> bins, |f₁| linear inside each), exact to the table's resolution. Immutable: shared by all threads.
/// </summary>
public sealed class FilterSampler
{
    /// <summary>Table bins over [−radius, radius]: the sampled density differs from |f₁| by O(1/Bins²) (linear interpolation).</summary>
    public const int Bins = 1024;

    private readonly PixelFilter _filter;
    private readonly double[] _cdf = [];
    private readonly double[] _values = [];

    /// <summary>E[sign f₁(x)] under the sampled density: ∫ f₁ / ∫ |f₁| (1 for the box and the Gaussian).</summary>
    public double SignMean1D { get; }

    public PixelFilter Filter => _filter;

    public FilterSampler(PixelFilter filter)
    {
        if (!(filter.Radius > 0) || double.IsInfinity(filter.Radius))
            throw new ArgumentOutOfRangeException(nameof(filter), filter.Radius, "A filter's radius must be positive and finite.");
        _filter = filter;
        SignMean1D = 1;
        if (filter.Kind == FilterKind.Box) return;
        _values = new double[Bins + 1];
        _cdf = new double[Bins + 1];
        double h = 2 * filter.Radius / Bins, signed = 0;
        for (int i = 0; i <= Bins; i++) _values[i] = filter.Evaluate(-filter.Radius + i * h);
        for (int i = 0; i < Bins; i++)
        {
            double a = Math.Abs(_values[i]), b = Math.Abs(_values[i + 1]);
            _cdf[i + 1] = _cdf[i] + (a + b) / 2 * h;
            signed += (_values[i] + _values[i + 1]) / 2 * h;
        }
        SignMean1D = signed / _cdf[Bins];
    }

    /// <summary>
    /// The offset from the pixel centre, in pixels, for a uniform number <paramref name="u"/> ∈ [0, 1); its sign factor
    /// (±1) goes to <paramref name="sign"/>.
    /// </summary>
    public double Sample(double u, out double sign)
    {
        sign = 1;
        if (_filter.Kind == FilterKind.Box) return (u - 0.5) * 2 * _filter.Radius;
        double target = u * _cdf[Bins];
        int lo = 0, hi = Bins;
        while (hi - lo > 1)
        {
            int mid = (lo + hi) >> 1;
            if (_cdf[mid] <= target) lo = mid; else hi = mid;
        }
        double h = 2 * _filter.Radius / Bins;
        double a = Math.Abs(_values[lo]), b = Math.Abs(_values[lo + 1]), rest = target - _cdf[lo];
        // Inside the bin |f| runs linearly from a to b: solve a t + (b − a) t²/(2h) = rest for t ∈ [0, h].
        double t;
        double slope = (b - a) / h;
        if (Math.Abs(slope) < 1e-12 * Math.Max(a, 1e-300)) t = a > 0 ? rest / a : h / 2;
        else t = (-a + Math.Sqrt(Math.Max(0, a * a + 2 * slope * rest))) / slope;
        t = Math.Clamp(t, 0, h);
        double x = -_filter.Radius + lo * h + t;
        sign = _values[lo] + _values[lo + 1] < 0 ? -1 : 1;
        return x;
    }
}
