/* Embree 3 side of the BLAS comparison (see run.sh): reads the exchange file written by BlasCompare,
   builds one triangle geometry on one thread, traces every ray with rtcIntersect1 and writes a hit mask.
   Usage: embree_bench <scene.bin> <mask.out>   Prints build and trace timings (best of repeats). */
#include <embree3/rtcore.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) { struct timespec ts; clock_gettime(CLOCK_MONOTONIC, &ts); return ts.tv_sec + 1e-9 * ts.tv_nsec; }
/* Process CPU time: on a shared machine it excludes the time other jobs hold the core. */
static double cpu(void) { struct timespec ts; clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); return ts.tv_sec + 1e-9 * ts.tv_nsec; }

static void fail(const char* m) { fprintf(stderr, "embree_bench: %s\n", m); exit(2); }

int main(int argc, char** argv)
{
    if (argc != 3) fail("usage: embree_bench <scene.bin> <mask.out>");
    FILE* f = fopen(argv[1], "rb");
    if (!f) fail("cannot open scene file");
    int nv, nt, nr;
    if (fread(&nv, 4, 1, f) != 1 || fread(&nt, 4, 1, f) != 1 || fread(&nr, 4, 1, f) != 1) fail("short header");
    float* verts = malloc(sizeof(float) * 3 * (size_t)nv);
    unsigned* tris = malloc(sizeof(unsigned) * 3 * (size_t)nt);
    double* rays = malloc(sizeof(double) * 6 * (size_t)nr);
    if (fread(verts, 4, 3 * (size_t)nv, f) != 3 * (size_t)nv || fread(tris, 4, 3 * (size_t)nt, f) != 3 * (size_t)nt
        || fread(rays, 8, 6 * (size_t)nr, f) != 6 * (size_t)nr) fail("short body");
    fclose(f);

    RTCDevice device = rtcNewDevice("threads=1");
    if (!device) fail("rtcNewDevice failed");
    double bestBuild = 1e30, bestBuildCpu = 1e30;
    RTCScene scene = NULL;
    for (int rep = 0; rep < 5; rep++)
    {
        if (scene) rtcReleaseScene(scene);
        double t0 = now(), c0 = cpu();
        scene = rtcNewScene(device);
        RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        float* vb = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), nv);
        unsigned* ib = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt);
        memcpy(vb, verts, sizeof(float) * 3 * (size_t)nv);
        memcpy(ib, tris, sizeof(unsigned) * 3 * (size_t)nt);
        rtcCommitGeometry(geom);
        rtcAttachGeometry(scene, geom);
        rtcReleaseGeometry(geom);
        rtcCommitScene(scene);
        double dt = now() - t0, dc = cpu() - c0;
        if (dt < bestBuild) bestBuild = dt;
        if (dc < bestBuildCpu) bestBuildCpu = dc;
    }

    unsigned char* mask = malloc((size_t)nr);
    struct RTCIntersectContext ctx;
    double bestTrace = 1e30, bestTraceCpu = 1e30;
    for (int rep = 0; rep < 7; rep++)
    {
        double t0 = now(), c0 = cpu();
        for (int i = 0; i < nr; i++)
        {
            const double* r = rays + 6 * (size_t)i;
            struct RTCRayHit rh;
            rh.ray.org_x = (float)r[0]; rh.ray.org_y = (float)r[1]; rh.ray.org_z = (float)r[2];
            rh.ray.dir_x = (float)(r[3] - r[0]); rh.ray.dir_y = (float)(r[4] - r[1]); rh.ray.dir_z = (float)(r[5] - r[2]);
            rh.ray.tnear = 0.0f; rh.ray.tfar = 1.0f; rh.ray.mask = 0xFFFFFFFFu; rh.ray.flags = 0; rh.ray.time = 0;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID; rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcInitIntersectContext(&ctx);
            rtcIntersect1(scene, &ctx, &rh);
            mask[i] = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
        double dt = now() - t0, dc = cpu() - c0;
        if (dt < bestTrace) bestTrace = dt;
        if (dc < bestTraceCpu) bestTraceCpu = dc;
    }
    long hits = 0;
    for (int i = 0; i < nr; i++) hits += mask[i];
    FILE* m = fopen(argv[2], "wb");
    if (!m || fwrite(mask, 1, (size_t)nr, m) != (size_t)nr) fail("cannot write mask");
    fclose(m);
    printf("embree  triangles=%d  build_1thread_s=%.4f  build_cpu_s=%.4f  trace_s=%.4f  trace_cpu_s=%.4f  rays_per_s=%.0f  hits=%ld\n",
        nt, bestBuild, bestBuildCpu, bestTrace, bestTraceCpu, nr / bestTrace, hits);
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
    return 0;
}
