using System;
using XPrimeRay.SceneHost.Validation;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Validation;

/// <summary>The validation oracles' own special functions, against tabulated values and exact integrals.</summary>
public class SpecialFunctionsTests
{
    [Fact]
    public void EllipticIntegralsMatchTabulatedValues()
    {
        // K(0) = π/2; K(1/√2) = Γ(1/4)²/(4√π) = 1.8540746773013719 (Abramowitz & Stegun 17.3); F(π/2, k) = K(k).
        Assert.Equal(Math.PI / 2, SpecialFunctions.EllipticK(0), 14);
        Assert.Equal(1.8540746773013719, SpecialFunctions.EllipticK(1 / Math.Sqrt(2)), 13);
        Assert.Equal(SpecialFunctions.EllipticK(0.7), SpecialFunctions.EllipticF(Math.PI / 2, 0.7), 13);
        // F(φ, 0) = φ.
        Assert.Equal(0.8, SpecialFunctions.EllipticF(0.8, 0), 14);
    }

    [Fact]
    public void GaussLegendreIsExactForPolynomialsUpToDegree39()
    {
        // A 20-point rule integrates degree ≤ 39 exactly: ∫₀¹ x³⁸ dx = 1/39 on one panel, to rounding.
        Assert.Equal(1.0 / 39, SpecialFunctions.GaussLegendre(x => Math.Pow(x, 38), 0, 1, 1), 14);
        Assert.Equal(2.0, SpecialFunctions.GaussLegendre(Math.Sin, 0, Math.PI, 4), 14);
    }
}
