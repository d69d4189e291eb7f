namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// Receives the concrete transport chosen for a frame (generic visitor: one instantiation per choice), with the type of
/// its segment start states.
/// </summary>
public interface ITransportConsumer
{
    void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct;
}
