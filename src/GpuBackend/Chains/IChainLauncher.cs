using ILGPU;
using ILGPU.Runtime;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>Launches one chain kernel over band rays <c>rays</c> with <c>slots</c> segment slots each (and waits for it).</summary>
public interface IChainLauncher<TStart, TOutcome> where TStart : unmanaged where TOutcome : unmanaged, IChainOutcome
{
    Accelerator Accelerator { get; }

    void Launch(ArrayView<int> rays, int slots, DeviceChains<TStart> chains, ArrayView<TOutcome> outcomes);
}
