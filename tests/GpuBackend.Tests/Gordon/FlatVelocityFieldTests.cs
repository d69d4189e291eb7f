using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Relativity.Gordon;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Gordon;

/// <summary>
/// The flat velocity table a GPU kernel reads (<see cref="FlatVelocityField{TRegions}"/> over <see cref="FlatVelocityRegion"/>s)
/// against the CPU's <see cref="MediumVelocityField"/> built from the same regions: v and its Jacobian bit for bit at random
/// points, inside, outside and across overlapping supports (first region wins), for every analytic law. Both evaluate the same
/// <see cref="AnalyticVelocity"/> and <see cref="VelocitySupport"/>, so any difference is a lost field or a changed rule.
/// </summary>
public sealed class FlatVelocityFieldTests
{
    [Fact]
    public void FlatRegionsAnswerAsTheCpuField()
    {
        var cpu = new MediumVelocityField(
        [
            new VelocityRegion(VelocityProfile.RigidRotation(new Double3(0, 0.6, 0.1), new Double3(0, 0.9, 1)),
                Affine3.Translation(new Double3(0, 0.9, 1)), FieldShapeType.SphereRadial, 0.8),
            new VelocityRegion(VelocityProfile.Vortex(1.5, 0.4, new Double3(0.2, 1, 0), new Double3(0.3, 0.5, 0.9)),
                Affine3.FromTrs(new Double3(0.4, 0.6, 0.8), new Double3(10, 20, 30), new Double3(1, 1, 1)), FieldShapeType.BoxVolume, 0.7),
            VelocityRegion.Everywhere(VelocityProfile.Uniform(new Double3(0.1, -0.2, 0.05))),
        ]);
        var flat = new FlatVelocityField<ArrayValues<FlatVelocityRegion>>(new ArrayValues<FlatVelocityRegion>(FlatVelocityRegion.Of(cpu)));
        var random = new Random(13);
        for (int i = 0; i < 2000; i++)
        {
            var p = new Double3(random.NextDouble() * 3 - 1.5, random.NextDouble() * 3 - 0.6, random.NextDouble() * 3 - 0.5);
            Double3 a = cpu.At(p, out VelocityGradient ja), b = flat.At(p, out VelocityGradient jb);
            Assert.Equal(a, b);
            Assert.Equal(ja.Dx, jb.Dx);
            Assert.Equal(ja.Dy, jb.Dy);
            Assert.Equal(ja.Dz, jb.Dz);
        }
    }

    [Fact]
    public void ExpressionVelocitiesHaveNoFlatForm()
    {
        var cpu = new MediumVelocityField([VelocityRegion.Everywhere(VelocityProfile.Expression(["0.1*y", "0", "0"]))]);
        var e = Assert.Throws<NotSupportedException>(() => FlatVelocityRegion.Of(cpu));
        Assert.Contains("Expression velocity", e.Message);
    }
}
