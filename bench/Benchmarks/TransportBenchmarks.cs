using BenchmarkDotNet.Attributes;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.Benchmarks;

/// <summary>
/// Tier-0 transport of 1024 rays through a Luneburg lens (every ray crosses it) per integrator: the
/// per-step cost of field evaluation + integration, and (with MemoryDiagnoser) allocations on the hot path.
/// </summary>
[MemoryDiagnoser]
public class TransportBenchmarks
{
    private SceneSnapshot _snapshot = null!;
    private FieldVolumes _volumes;
    private TransportSettings _settings;
    private RayState3[] _rays = null!;

    [Params(IntegratorKind.RK4, IntegratorKind.DOPRI5, IntegratorKind.Verlet)]
    public IntegratorKind Integrator { get; set; }

    [GlobalSetup]
    public void Setup()
    {
        var scene = new SceneDescription
        {
            Fields = [new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 1 }],
            Render = new RenderSettingsDesc { Integrator = Integrator, StepLength = 0.02, Tolerance = 1e-8 },
        };
        _snapshot = SnapshotBuilder.Build(scene);
        _volumes = FieldVolumes.Of(_snapshot);
        _settings = TransportSettings.From(_snapshot.Render);
        _rays = new RayState3[1024];
        for (int i = 0; i < _rays.Length; i++)
        {
            double h = (i % 32 - 15.5) / 17.0, v = (i / 32 - 15.5) / 17.0;
            _rays[i] = new RayState3(new Double3(h, v, -3), Double3.UnitZ);
        }
    }

    [Benchmark(Description = "1024 rays through a Luneburg lens")]
    public long Trace()
    {
        long steps = 0;
        var field = _snapshot.FieldSystem;
        foreach (RayState3 ray in _rays)
        {
            var sink = new CountSink();
            steps += Integrator switch
            {
                IntegratorKind.RK4 => Run<RungeKutta4<GrinState>>(field, ray, ref sink),
                IntegratorKind.DOPRI5 => Run<DormandPrince5<GrinState>>(field, ray, ref sink),
                _ => Run<StormerVerlet<GrinState>>(field, ray, ref sink),
            };
        }
        return steps;
    }

    private long Run<TIntegrator>(FieldSystem field, RayState3 ray, ref CountSink sink) where TIntegrator : struct, IIntegrator<GrinState>
    {
        TIntegrator integrator = default;
        return GrinTransport.Advance(in field, ref integrator, ray, in _settings, in _volumes, ref sink).Steps;
    }

    private struct CountSink : ISegmentSink
    {
        public int Count;
        public bool Accept(in RaySeg segment) { Count++; return true; }
    }
}
