using BenchmarkDotNet.Attributes;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.Benchmarks.Blas;

/// <summary>
/// Triangle BLAS on the 401k-triangle terrain (<see cref="BlasWorkload"/>): build time on one thread and on all
/// cores, and single-threaded straight primary rays for a 512×512 frame (closest and any hit). Rays/s =
/// 262,144 / mean. Run: <c>dotnet run -c Release --project bench/Benchmarks -- --filter '*BlasBenchmarks*'</c>.
/// </summary>
[MemoryDiagnoser]
public class BlasBenchmarks
{
    private TriangleMesh _mesh = null!;
    private TriangleBvh _bvh = null!;
    private (Double3 A, Double3 B)[] _rays = null!;

    [GlobalSetup]
    public void Setup()
    {
        _mesh = BlasWorkload.Mesh();
        _bvh = TriangleBvh.Build(_mesh);
        _rays = BlasWorkload.PrimaryRays();
    }

    [Benchmark]
    public TriangleBvh BuildOneThread() => TriangleBvh.Build(_mesh, new TriangleBvhBuildOptions { MaxDegreeOfParallelism = 1 });

    [Benchmark]
    public TriangleBvh BuildAllCores() => TriangleBvh.Build(_mesh);

    [Benchmark(OperationsPerInvoke = BlasWorkload.Width * BlasWorkload.Height)]
    public int PrimaryClosestHit()
    {
        int hits = 0;
        foreach ((Double3 a, Double3 b) in _rays)
            if (_bvh.ClosestHit(a, b, out MeshHit hit)) hits += hit.Triangle & 1;
        return hits;
    }

    [Benchmark(OperationsPerInvoke = BlasWorkload.Width * BlasWorkload.Height)]
    public int PrimaryAnyHit()
    {
        int hits = 0;
        foreach ((Double3 a, Double3 b) in _rays)
            if (_bvh.AnyHit(a, b)) hits++;
        return hits;
    }
}
