using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// Receives the combined metric of media on a curved background (generic visitor: one instantiation per
/// background × index representation, so the transport built from it is fully specialised).
/// </summary>
public interface ICurvedGordonConsumer
{
    void Run<TBackground, TIndex>(CurvedGordonMetric<TBackground, TIndex, CurvedMedium> metric)
        where TBackground : struct, IMetricField
        where TIndex : struct, IRefractiveIndexField;
}
