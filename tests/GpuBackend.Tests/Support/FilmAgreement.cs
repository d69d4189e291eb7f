using System;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;

namespace XPrimeRay.GpuBackend.Tests.Support;

/// <summary>
/// A GPU film against the CPU backend's (the reference), with the tolerances <see cref="Rendering.CpuAgreementTests"/> explains:
/// bit for bit (radiance and every AOV) on ILGPU's CPU accelerator; on a CUDA card ≥ 99.9 % equal termination masks and
/// |Δ radiance| ≤ 1e-3 on the pixels whose masks agree.
/// </summary>
public static class FilmAgreement
{
    public static void Assert(GpuDevice device, FilmBuffer cpu, FilmBuffer gpu, string what)
    {
        var m = CompareMetrics.Of(cpu, gpu);
        int pixels = cpu.Width * cpu.Height;
        int terminationMismatches = 0;
        for (int p = 0; p < pixels; p++) if (cpu.Termination[p] != gpu.Termination[p]) terminationMismatches++;
        if (!device.IsCuda)
        {
            Xunit.Assert.True(m.MaxAbsDifference == 0, $"{what}: max |Δ radiance| = {m.MaxAbsDifference:G3} on the CPU accelerator (must be 0)");
            Xunit.Assert.Equal(0, terminationMismatches);
            Xunit.Assert.Equal(cpu.StepCount, gpu.StepCount);
            Xunit.Assert.Equal(cpu.FrequencyRatio, gpu.FrequencyRatio);
            Xunit.Assert.Equal(cpu.HitDistance, gpu.HitDistance);
            Xunit.Assert.Equal(cpu.Normal, gpu.Normal);
            Xunit.Assert.Equal(cpu.Universe, gpu.Universe);
            Xunit.Assert.Equal(cpu.InstanceId, gpu.InstanceId);
            Xunit.Assert.Equal(cpu.PrimitiveId, gpu.PrimitiveId);
            Xunit.Assert.Equal(cpu.Barycentrics, gpu.Barycentrics);
            return;
        }
        Xunit.Assert.True(terminationMismatches <= pixels / 1000, $"{what}: {terminationMismatches} of {pixels} termination codes differ (> 0.1 %)");
        for (int p = 0; p < pixels; p++)
        {
            if (cpu.Termination[p] != gpu.Termination[p]) continue;
            for (int c = 0; c < 3; c++)
                Xunit.Assert.True(Math.Abs(cpu.Radiance[3 * p + c] - gpu.Radiance[3 * p + c]) <= 1e-3, $"{what}: pixel {p} channel {c} differs by more than 1e-3");
        }
    }
}
