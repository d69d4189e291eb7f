using System;

namespace XPrimeRay.SceneHost.Output;

/// <summary>Display transform settings: a linear exposure multiplier, then a tone curve, then the sRGB OETF.</summary>
public sealed record ToneMapSettings
{
    private readonly double _exposure = 1.0;
    private readonly ToneCurve _curve = ToneCurve.Clamp;

    /// <summary>Creates settings; <paramref name="exposure"/> must be finite and non-negative.</summary>
    public ToneMapSettings(double exposure = 1.0, ToneCurve curve = ToneCurve.Clamp)
    {
        Exposure = exposure;
        Curve = curve;
    }

    /// <summary>Linear multiplier applied to radiance before the curve (2 = one stop brighter).</summary>
    public double Exposure
    {
        get => _exposure;
        init => _exposure = double.IsFinite(value) && value >= 0
            ? value
            : throw new ArgumentOutOfRangeException(nameof(Exposure), value, "Exposure multiplier must be finite and >= 0.");
    }

    /// <summary>Compression curve applied after exposure.</summary>
    public ToneCurve Curve
    {
        get => _curve;
        init => _curve = Enum.IsDefined(value) ? value : throw new ArgumentOutOfRangeException(nameof(Curve), value, "Unknown tone curve.");
    }

    /// <summary>Exposure 1, clamp: plain sRGB encoding.</summary>
    public static ToneMapSettings Default { get; } = new();
}
