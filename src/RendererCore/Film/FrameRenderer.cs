using System;
using System.Threading.Tasks;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// The two-pass film pipeline (charter §10–§11) over row bands: Pass-1 integrates every ray of the band
/// into segment chains in parallel; Pass-2 runs broadphase, narrowphase and shading per ray, also in
/// parallel (geometry is internal). Each row is written by exactly one worker and each pixel's samples are
/// summed in sample order, so the image is identical at any thread count.
/// </summary>
public static class FrameRenderer
{
    /// <summary>Renders the snapshot's camera view with the transport its render settings select.</summary>
    public static FilmBuffer Render(SceneSnapshot snapshot, RenderOptions options, RenderStats stats)
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        TransportSelector.Run(snapshot, new BandRunner(snapshot, options, stats, film));
        return film;
    }

    /// <summary>Renders with an explicit transport (tests, custom tiers).</summary>
    public static FilmBuffer Render<TTransport>(SceneSnapshot snapshot, in TTransport transport, RenderOptions options, RenderStats stats)
        where TTransport : struct, IRayTransport
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        new BandRunner(snapshot, options, stats, film).Run(transport);
        return film;
    }

    /// <summary>Runs the bands for one concrete transport type.</summary>
    internal sealed class BandRunner : ITransportConsumer
    {
        private readonly SceneSnapshot _snapshot;
        private readonly RenderOptions _options;
        private readonly RenderStats _stats;
        private readonly FilmBuffer _film;

        public BandRunner(SceneSnapshot snapshot, RenderOptions options, RenderStats stats, FilmBuffer film)
        {
            _snapshot = snapshot; _options = options; _stats = stats; _film = film;
        }

        public void Run<TTransport>(TTransport transport) where TTransport : struct, IRayTransport
        {
            var camera = new PinholeCamera(_snapshot.Camera);
            var geometry = new AnalyticGeometryQuery(_snapshot);
            var background = new Background(_snapshot.Background);
            int width = _film.Width, height = _film.Height;
            int spp = Math.Max(1, _snapshot.Camera.SamplesPerPixel);
            int bandRows = Math.Max(1, _options.RowsPerBand);
            var buffers = new SegmentChainBuffer[bandRows];
            var records = new RayRecord[bandRows][];
            for (int i = 0; i < bandRows; i++) { buffers[i] = new SegmentChainBuffer(); records[i] = new RayRecord[width * spp]; }
            var parallel = new ParallelOptions { MaxDegreeOfParallelism = Math.Max(1, _options.Threads) };
            ulong seed = _snapshot.Render.Seed;

            for (int y0 = 0; y0 < height; y0 += bandRows)
            {
                if (_options.Cancellation.IsCancellationRequested) break;
                int rows = Math.Min(bandRows, height - y0);
                using (new PerfScope(_stats, "pass1"))
                {
                    Parallel.For(0, rows, parallel, r =>
                    {
                        var counters = new RowCounters();
                        Pass1Row(transport, camera, y0 + r, width, spp, seed, buffers[r], records[r], ref counters);
                        _stats.Add(counters);
                    });
                }
                using (new PerfScope(_stats, "pass2"))
                {
                    Parallel.For(0, rows, parallel, r =>
                    {
                        var counters = new RowCounters();
                        Pass2Row(geometry, background, y0 + r, width, spp, buffers[r], records[r], ref counters);
                        _stats.Add(counters);
                    });
                }
                _film.RowsDone = y0 + rows;
                _options.Progress?.Report(new RenderProgress(_film.RowsDone, height));
            }
        }

        private void Pass1Row<TTransport>(in TTransport transport, in PinholeCamera camera, int py, int width, int spp,
            ulong seed, SegmentChainBuffer buffer, RayRecord[] records, ref RowCounters counters)
            where TTransport : struct, IRayTransport
        {
            buffer.Clear();
            for (int px = 0; px < width; px++)
            for (int s = 0; s < spp; s++)
            {
                double u = 0.5, v = 0.5;
                if (spp > 1)
                {
                    ulong state = Hashing.PixelSeed(px, py, s, seed);
                    u = Hashing.NextUnit(ref state);
                    v = Hashing.NextUnit(ref state);
                }
                RayState3 ray = camera.GenerateRay(px, py, u, v);
                var sink = new ChainSink(buffer, _options.MaxSegmentsPerRay);
                int start = buffer.Count;
                TransportResult result = transport.Advance(ray, ref sink);
                records[px * spp + s] = new RayRecord { Start = start, Count = buffer.Count - start, Result = result };
                counters.Rays++;
                counters.Steps += result.Steps;
                counters.Segments += result.Segments;
                counters.RejectedSteps += result.RejectedSteps;
            }
        }

        private void Pass2Row(in AnalyticGeometryQuery geometry, Background background, int py, int width, int spp,
            SegmentChainBuffer buffer, RayRecord[] records, ref RowCounters counters)
        {
            for (int px = 0; px < width; px++)
            {
                Double3 sum = default;
                for (int s = 0; s < spp; s++)
                {
                    ref RayRecord rec = ref records[px * spp + s];
                    Double3 radiance = ShadeRay(geometry, background, buffer.Slice(rec.Start, rec.Count), rec.Result,
                        out bool hit, out GeometryHit h, out Double3 facingNormal, out double pathToHit, ref counters);
                    sum += radiance;
                    if (s == 0) WriteAovs(py * width + px, rec.Result, hit, h, facingNormal, pathToHit);
                }
                Double3 mean = sum / spp;
                int o = (py * width + px) * 3;
                _film.Radiance[o] = (float)mean.X; _film.Radiance[o + 1] = (float)mean.Y; _film.Radiance[o + 2] = (float)mean.Z;
            }
        }

        private Double3 ShadeRay(in AnalyticGeometryQuery geometry, Background background, ReadOnlySpan<RaySeg> chain,
            in TransportResult result, out bool hit, out GeometryHit h, out Double3 facingNormal, out double pathToHit,
            ref RowCounters counters)
        {
            var sink = new FirstHitSink<AnalyticGeometryQuery, NullSink>(geometry, default);
            foreach (ref readonly RaySeg seg in chain)
            {
                if (sink.Accept(in seg)) continue;
                if (!sink.Hit) break;
                counters.Candidates += sink.Candidates;
                counters.Hits++;
                hit = true;
                h = sink.HitInfo;
                pathToHit = sink.PathToHit;
                Double3 dir = seg.B - seg.A;
                facingNormal = Double3.Dot(h.Normal, dir) > 0 ? -h.Normal : h.Normal;
                int material = _snapshot.Instances.MaterialIndex[h.InstanceIndex];
                return SurfaceShading.Shade(_snapshot.Materials, material, _snapshot.Light, h.Position, facingNormal);
            }
            counters.Candidates += sink.Candidates;
            hit = false; h = default; facingNormal = default; pathToHit = -1;
            switch (result.Termination)
            {
                case TerminationCode.Escaped: counters.Escaped++; return background.Radiance(result.Final.Direction);
                case TerminationCode.MaxSteps: counters.MaxSteps++; return default;
                case TerminationCode.NumericalFailure: counters.Failures++; return default;
                default: return default;
            }
        }

        private void WriteAovs(int pixel, in TransportResult result, bool hit, in GeometryHit h, Double3 normal, double pathToHit)
        {
            _film.Termination[pixel] = (byte)(hit ? TerminationCode.Hit : result.Termination);
            _film.StepCount[pixel] = result.Steps;
            if (!hit) return;
            _film.HitDistance[pixel] = (float)pathToHit;
            _film.InstanceId[pixel] = h.InstanceIndex;
            _film.Normal[pixel * 3] = (float)normal.X; _film.Normal[pixel * 3 + 1] = (float)normal.Y; _film.Normal[pixel * 3 + 2] = (float)normal.Z;
        }
    }
}
