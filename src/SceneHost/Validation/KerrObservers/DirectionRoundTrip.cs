using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.SceneHost.Tracing;

namespace XPrimeRay.SceneHost.Validation.KerrObservers;

/// <summary>
/// The map between a camera's local look directions and the photons' constants of motion (b, q²), both ways, for random
/// directions: the renderer's camera tetrad (built by TransportSelector for the scene) launches k = −u + n and its constants
/// are read off in the chart (FirstIntegrals); the oracle sends the same direction through aberration and James et al.'s
/// inverse map (<see cref="ExpectedCamera.PhotonDirection"/>, <see cref="FidoFrame.Constants"/>) and back through the forward
/// map (<see cref="FidoFrame.PhotonDirection"/>, <see cref="ExpectedCamera.LookDirection"/>).
/// </summary>
internal sealed class DirectionRoundTrip(ExpectedCamera expected, int count, int seed) : IGeodesicTransportConsumer
{
    /// <summary>Largest |b_renderer − b_oracle|/(1 + |b|) and |q²_renderer − q²_oracle|/(1 + q² + b²).</summary>
    public double WorstConstants;
    /// <summary>Largest component of (look direction after the oracle's round trip − the one sent in).</summary>
    public double WorstDirection;
    /// <summary>The smallest |n_r|, |n_θ| among the samples (the round trip's conditioning: √R, √Θ near turning points).</summary>
    public double SmallestComponent = double.PositiveInfinity;

    public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
        where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
    {
        var rng = new Random(seed);
        ObserverTetrad tetrad = transport.CameraTetrad;
        TMetric metric = transport.Metric;
        FidoFrame fido = expected.Fido;
        for (int i = 0; i < count; i++)
        {
            // Uniform on the sphere: z = cos θ uniform, azimuth uniform.
            double z = 2 * rng.NextDouble() - 1, phi = 2 * Math.PI * rng.NextDouble(), s = Math.Sqrt(1 - z * z);
            var look = new Double3(s * Math.Cos(phi), s * Math.Sin(phi), z);

            var state = new RayState4(in tetrad.Position, tetrad.Momentum(look, transport.Settings.TimeDirection));
            FirstIntegrals f = GeodesicTracer.IntegralsOf(in metric, in state);
            double bRender = f.AngularMomentumZ / f.Energy, q2Render = f.Carter / (f.Energy * f.Energy);

            Double3 nF = expected.PhotonDirection(look);
            (double b, double q2, int radial, int polar) = fido.Constants(nF);
            WorstConstants = Math.Max(WorstConstants, Math.Max(Math.Abs(bRender - b) / (1 + Math.Abs(b)), Math.Abs(q2Render - q2) / (1 + q2 + b * b)));
            SmallestComponent = Math.Min(SmallestComponent, Math.Min(Math.Abs(nF.X), Math.Abs(nF.Y)));

            Double3 back = expected.LookDirection(fido.PhotonDirection(b, q2, radial, polar, out _));
            WorstDirection = Math.Max(WorstDirection, (back - look).MaxAbsComponent());
        }
    }
}
