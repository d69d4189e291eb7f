using ILGPU;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// Pass-1 and Pass-2 of a GRIN (Tier-0) camera ray per thread: <see cref="GrinKernel{TIntegrator}"/>'s ray with each segment
/// tested on the device as it is produced (<see cref="DeviceHitSink{TStart}"/>), the ray stopped at its first hit. No chain is stored.
/// </summary>
public static class GrinHitKernel<TIntegrator> where TIntegrator : unmanaged, IIntegrator<GrinState>
{
    /// <summary>Band ray <c>index</c> (pixel = index / Samples within the band from row Row0, sample = index % Samples).</summary>
    public static void Trace(Index1D index, GrinFrame frame, DeviceGeometry geometry, DeviceRefinePolicy policy,
        ArrayView<GrinOutcome> outcomes, ArrayView<DeviceHit<RayState3>> hits)
    {
        int pixel = index / frame.Samples, sample = index % frame.Samples;
        var sink = new DeviceHitSink<RayState3>(in geometry, policy, frame.MaxSegmentsPerRay);
        outcomes[index] = GrinOutcome.Of(GrinKernel<TIntegrator>.TraceRay(in frame, pixel % frame.Width, frame.Row0 + pixel / frame.Width, sample, ref sink));
        hits[index] = sink.Result;
    }
}
