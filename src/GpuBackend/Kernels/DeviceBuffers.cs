using System;
using System.Collections.Generic;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>The device buffers of one flattened frame, freed together when the frame is done.</summary>
public sealed class DeviceBuffers : IDisposable
{
    private readonly List<IDisposable> _buffers = [];

    public TBuffer Keep<TBuffer>(TBuffer buffer) where TBuffer : IDisposable
    {
        _buffers.Add(buffer);
        return buffer;
    }

    public void Dispose()
    {
        foreach (IDisposable b in _buffers) b.Dispose();
        _buffers.Clear();
    }
}
