using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Tests.Fields.Expressions;

/// <summary>
/// Index formulas covering every operator and function, each with a sampling box where it is smooth and well
/// away from singularities and branch cuts (and, for abs/min/max, a filter that skips points near kinks).
/// </summary>
internal sealed record SampleFormula(string Formula, Double3 Low, Double3 High, Func<Double3, bool>? Keep = null)
{
    public static readonly IReadOnlyList<SampleFormula> All =
    [
        new("(1 + 0.5/r)^3 / (1 - 0.5/r)", new(0.6, 0.6, 0.6), new(1.2, 1.2, 1.2)),
        new("1.5 + 0.1*y", Cube(-1), Cube(1)),
        new("sqrt(2 - r^2)", Cube(-0.5), Cube(0.5)),
        new("1 + exp(-r^2)", Cube(-1), Cube(1)),
        new("1 + 0.2*sin(3*x)*cos(2*y) + 0.1*tan(z/2)", Cube(-1), Cube(1)),
        new("1.2 + atan2(y, x)/10 + 0.05*atan(z)", new(0.2, -1, -1), new(1, 1, 1)),
        new("log(2 + x*x) + asin(y/3) - acos(z/3)", Cube(-1), Cube(1)),
        new("cosh(x/2) + sinh(y/3) * tanh(z)", Cube(-1), Cube(1)),
        new("abs(x - 0.3) + min(y, z) + max(x*y, 0.1)", Cube(-1), Cube(1),
            p => Math.Abs(p.X - 0.3) > 1e-3 && Math.Abs(p.Y - p.Z) > 1e-3 && Math.Abs(p.X * p.Y - 0.1) > 1e-3),
        new("pow(x*x + 1, y) + 2^z", Cube(-1), Cube(1)),
        new("(x^2 + y^2)^1.5 / (1 + z^4) - x^-2", new(0.5, -1, -1), new(1.5, 1, 1)),
        new("1 + r + r^2*x - 3*y*z/(1 + r)", Cube(-1), Cube(1)),
        new("-x^2 + 2^-y + e^z*pi + z^y", new(-1, -1, 0.5), new(1, 1, 1.5)),
        new("1 + 0.1*exp(-(x^2 + y^2)/0.5)*cos(4*r)", Cube(-1), Cube(1)),
    ];

    public static SampleFormula Named(string formula) => All.Single(s => s.Formula == formula);

    private static Double3 Cube(double s) => new(s, s, s);

    /// <summary>Deterministic points in the box that pass <see cref="Keep"/>.</summary>
    public IEnumerable<Double3> Points(int count, int seed)
    {
        var random = new Random(seed);
        int produced = 0;
        while (produced < count)
        {
            var p = new Double3(
                Low.X + (High.X - Low.X) * random.NextDouble(),
                Low.Y + (High.Y - Low.Y) * random.NextDouble(),
                Low.Z + (High.Z - Low.Z) * random.NextDouble());
            if (Keep is not null && !Keep(p)) continue;
            produced++;
            yield return p;
        }
    }

    public override string ToString() => Formula;
}
