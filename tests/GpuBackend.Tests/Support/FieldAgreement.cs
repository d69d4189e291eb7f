using System;
using System.Reflection;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Tests.Support;

/// <summary>
/// A device result against the CPU's, field by field (by reflection, nested rays and vectors too): integers exactly, doubles
/// to <see cref="Relative"/> (the 1e-9 relative for single rays) on a CUDA card, bit for bit on ILGPU's CPU
/// accelerator, where both run the same IL through the same JIT.
/// </summary>
public static class FieldAgreement
{
    public const double Relative = 1e-9;

    public static void Assert(GpuDevice device, object cpu, object gpu, string where)
    {
        foreach (FieldInfo f in cpu.GetType().GetFields(BindingFlags.Public | BindingFlags.Instance))
        {
            object? a = f.GetValue(cpu), b = f.GetValue(gpu);
            string name = $"{where}: {f.Name}";
            switch (a)
            {
                case double x:
                    double y = (double)b!;
                    if (!device.IsCuda) Xunit.Assert.True(BitConverter.DoubleToInt64Bits(x) == BitConverter.DoubleToInt64Bits(y), $"{name}: {x:R} vs {y:R}");
                    else Xunit.Assert.True(x == y || Math.Abs(x - y) <= Relative * (1 + Math.Abs(x)), $"{name}: {x:R} vs {y:R}");
                    break;
                case Double3 or RayState3 or RayState4: Assert(device, a, b!, name); break;
                case Vector4d u:
                    var v = (Vector4d)b!;
                    for (int mu = 0; mu < 4; mu++) Assert(device, new Double3(u[mu], 0, 0), new Double3(v[mu], 0, 0), $"{name}[{mu}]");
                    break;
                default: Xunit.Assert.Equal(a, b); break;
            }
        }
    }
}
