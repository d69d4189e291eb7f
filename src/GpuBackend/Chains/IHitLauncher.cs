using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Traversal;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>
/// Launches one hit kernel (Pass-1 with the device Pass-2 on each segment as it is produced) over band rays 0 … rays − 1,
/// and waits for it.
/// </summary>
public interface IHitLauncher<TStart, TOutcome> where TStart : unmanaged where TOutcome : unmanaged, IChainOutcome
{
    Accelerator Accelerator { get; }

    void Launch(int rays, ArrayView<TOutcome> outcomes, ArrayView<DeviceHit<TStart>> hits);
}
