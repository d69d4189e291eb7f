using System;
using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// A metric scene that cannot be rendered as set up: its camera's observer cannot exist where the camera is (inside a
/// horizon or ergoregion, on an extremal horizon), or the camera has no chart point (the origin of a spherical chart,
/// inside a wormhole's throat). Raised before any ray is traced; the message says where and how to fix it.
/// </summary>
public sealed class MetricSetupException : Exception
{
    public MetricSetupException(string message, Exception? inner = null) : base(message, inner) { }
}
