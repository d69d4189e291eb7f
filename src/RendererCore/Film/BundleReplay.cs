using System;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// The transport a camera sample's ray bundle (<see cref="Footprints.RayBundle"/>) traces its neighbours through in a row
/// of the lane-parallel GRIN transport: a neighbour the row traced already in lanes (film x or y + <see cref="Footprints.RayBundle.Offset"/>,
/// recognised by its start state's bits) has its chain replayed into the sink, which sees the segments the transport
/// would emit, bit for bit; any other ray (the other side's neighbours, a chain the segment cap cut) goes through the
/// transport itself.
/// </summary>
/// <remarks>
/// A replay that its sink stops reports <see cref="TerminationCode.Stopped"/> with the rest of the whole ray's result (the
/// bundle reads no result from the sinks that stop: the tangent-plane crossing).
/// </remarks>
internal readonly struct BundleReplay<TTransport>(TTransport transport, GrinLaneRowScratch row, int sample) : IRayTransport
    where TTransport : struct, IRayTransport
{
    public TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink
    {
        for (int axis = 0; axis < 2; axis++)
        {
            int b = 2 * sample + axis;
            ref RayRecord record = ref row.BundleRecords[b];
            if (record.Result.Termination is TerminationCode.NoRay or TerminationCode.Stopped || !SameBits(in row.BundleStarts[b], in start)) continue;
            ReadOnlySpan<RaySeg> chain = row.Bundle.Slice(record.Start, record.Count);
            for (int i = 0; i < chain.Length; i++)
                if (!sink.Accept(in chain[i])) return record.Result with { Termination = TerminationCode.Stopped };
            return record.Result;
        }
        return transport.Advance(start, ref sink);
    }

    private static bool SameBits(in RayState3 a, in RayState3 b) =>
        Same(a.Position.X, b.Position.X) && Same(a.Position.Y, b.Position.Y) && Same(a.Position.Z, b.Position.Z)
        && Same(a.Direction.X, b.Direction.X) && Same(a.Direction.Y, b.Direction.Y) && Same(a.Direction.Z, b.Direction.Z)
        && Same(a.PathLength, b.PathLength) && Same(a.InterfaceLoss, b.InterfaceLoss);

    private static bool Same(double a, double b) => BitConverter.DoubleToInt64Bits(a) == BitConverter.DoubleToInt64Bits(b);
}
