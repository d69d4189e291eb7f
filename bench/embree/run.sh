#!/usr/bin/env bash
# Side-by-side BLAS benchmark against Embree 3 (rtcIntersect1, one thread) on the same 401k-triangle mesh and 512×512
# camera rays. Both run as separate processes pinned to ONE CPU (taskset -c $CPU), in interleaved rounds (the order
# alternates), ours with tiered compilation off as the CLI ships. Each process times its build (best of 5) and its
# closest-hit queries (best of 7) after one warm-up; the summary gives per-round ratios (median, min–max), the whole
# process times, hit-mask agreement, and our wide tree against the binary tree it is collapsed from (cost and hits). Installs Embree (Debian libembree-dev) when run as root with apt-get;
# otherwise, where its header or library is missing, it says so and exits 0 (skip).
# Then the CLI's whole per-ray cost on the same mesh and camera, the renderer's frame beside the kernel in one process
# (BlasCompare --pass2), and mesh-import speed (OBJ and .glb of the mesh).
# Usage: bench/embree/run.sh [workdir]      (env: CPU=core to pin to, default 0; ROUNDS, default 5)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work="${1:-${TMPDIR:-/tmp}/xprimeray-blas-compare}"
cpu="${CPU:-0}"; rounds="${ROUNDS:-5}"
mkdir -p "$work"

has_embree() { echo '#include <embree3/rtcore.h>' | "${CC:-cc}" -E -x c - >/dev/null 2>&1; }
if ! has_embree && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
  echo "installing libembree-dev (apt-get)…" >&2
  apt-get install -y -qq libembree-dev >/dev/null 2>&1 || { apt-get update -qq && apt-get install -y -qq libembree-dev >/dev/null 2>&1; } || true
fi
for tool in "${CC:-cc}" taskset python3; do
  command -v "$tool" >/dev/null 2>&1 || { echo "SKIP embree: $tool not found"; exit 0; }
done
if ! has_embree; then
  echo "SKIP embree: header embree3/rtcore.h not found (Debian: libembree-dev)"; exit 0
elif ! "${CC:-cc}" -O2 -o "$work/embree_bench" "$here/embree_bench.c" -lembree3 2>"$work/cc.log"; then
  echo "SKIP embree: could not build or link against libembree3 (see $work/cc.log)"; exit 0
fi
dotnet build -c Release -v q --nologo "$here/BlasCompare.csproj" >/dev/null
ours="$here/bin/Release/net10.0/XPrimeRay.BlasCompare"
"$ours" "$work" --write

echo "machine: $(uname -m), $(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | cut -d: -f2- | xargs), $(nproc) cores; $(date -u +%Y-%m-%dT%H:%MZ); load $(cut -d' ' -f1-3 /proc/loadavg); pinned to CPU $cpu; $rounds rounds"
: > "$work/rounds.txt"; : > "$work/import.txt"; : > "$work/pass2.txt"
for r in $(seq "$rounds"); do
  run_ours() { s=$EPOCHREALTIME; line=$(taskset -c "$cpu" "$ours" "$work"); e=$EPOCHREALTIME; echo "$line  process_s=$(awk "BEGIN{print $e - $s}")" >> "$work/rounds.txt"; }
  run_embree() { s=$EPOCHREALTIME; line=$(taskset -c "$cpu" "$work/embree_bench" "$work/scene.bin" "$work/embree.mask"); e=$EPOCHREALTIME; echo "$line  process_s=$(awk "BEGIN{print $e - $s}")" >> "$work/rounds.txt"; }
  if [ $((r % 2)) = 1 ]; then run_ours; run_embree; else run_embree; run_ours; fi
  # Mesh import, the same mesh as OBJ and as binary glTF, a fresh pinned process each (first import = what the CLI pays).
  for f in obj glb; do taskset -c "$cpu" "$ours" "$work" --import "$work/terrain.$f" >> "$work/import.txt"; done
  # The renderer's frame (Pass-2 fused with Pass-1: camera rays, transport, TLAS, BLAS, shadow rays, shading, film; no
  # image encoding) in one process beside the kernel on the same camera rays and on the frame's shadow rays.
  taskset -c "$cpu" "$ours" "$work" --pass2 "$work/straight.json" >> "$work/pass2.txt"
done
# The renderer's whole per-ray cost on the same mesh and camera: the CLI (as shipped, one thread, pinned) at 512² and
# at 1 pixel, interleaved; the difference of their CPU times is what the 262,144 rays cost (camera, TLAS, BLAS, shadow
# rays, shading, film, PNG encoding), beside the render's own "trace" stage (wall) from --stats.
root="$(cd "$here/../.." && pwd)"
"$root/xprimeray" --version >/dev/null
python3 - "$work" "$cpu" "$rounds" "$root/xprimeray" <<'PY'
import os, subprocess, sys, json
work, cpu, rounds, cli = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
with open(work + "/cli.txt", "w") as out:
    for r in range(rounds):
        for scene in (("straight", "straight-1px") if r % 2 == 0 else ("straight-1px", "straight")):
            stats = "%s/stats-%s.json" % (work, scene)
            p = subprocess.Popen(["taskset", "-c", cpu, cli, "render", "%s/%s.json" % (work, scene), "-o", work + "/cli.png",
                                  "--threads", "1", "--stats", stats, "-q"])
            _, status, ru = os.wait4(p.pid, 0)
            if status != 0: sys.exit("the CLI failed on %s.json" % scene)
            d = json.load(open(stats))
            out.write("%s cpu_s=%.4f trace_ms=%.2f blas_ms=%.2f rays=%d secondary_rays=%d hits=%d\n" % (
                scene, ru.ru_utime + ru.ru_stime, d["stage_ms"].get("trace", 0), d["stage_ms"].get("blas", 0),
                d["counters"].get("rays", 0), d["counters"].get("secondary_steps", 0), d["counters"].get("hits", 0)))
PY
python3 - "$work" <<'PY'
import statistics, sys
work = sys.argv[1]
rows = {"ours": [], "embree": []}
for line in open(work + "/rounds.txt"):
    f = line.split()
    rows[f[0]].append({k: float(v) for k, v in (x.split("=") for x in f[1:]) if k != "triangles"})
def med(code, key): return statistics.median(r[key] for r in rows[code])
pairs = list(zip(rows["ours"], rows["embree"]))
def ratio(f):
    v = sorted(f(o, e) for o, e in pairs)
    return "%.3f (min %.3f, max %.3f)" % (statistics.median(v), v[0], v[-1])
for code in ("ours", "embree"):
    print("%-7s build 1 thread %.4f s, queries %.4f s (%.0f rays/s), whole process %.2f s (medians of %d rounds)" % (
        code, med(code, "build_1thread_s"), med(code, "trace_s"), med(code, "rays_per_s"), med(code, "process_s"), len(rows[code])))
print("throughput ours/embree:", ratio(lambda o, e: o["rays_per_s"] / e["rays_per_s"]))
print("build time ours/embree, 1 thread:", ratio(lambda o, e: o["build_1thread_s"] / e["build_1thread_s"]))
print("cpu time: throughput", ratio(lambda o, e: e["trace_cpu_s"] / o["trace_cpu_s"]), "; build", ratio(lambda o, e: o["build_cpu_s"] / e["build_cpu_s"]))
a, b = open(work + "/ours.mask", "rb").read(), open(work + "/embree.mask", "rb").read()
same = sum(x == y for x, y in zip(a, b))
print("hit masks: %.4f%% equal (%d of %d differ)" % (100.0 * same / len(a), len(a) - same, len(a)))
o = rows["ours"]
print("ours, wide vs binary tree (same process, CPU time): binary/wide %s; rays with the same hit (triangle, t, u, v) as the binary tree: %d of %d in every round: %s" % (
    ratio(lambda o, e: o["trace_binary_cpu_s"] / o["trace_cpu_s"]), min(r["same_hits_as_binary"] for r in o), len(a),
    all(r["same_hits_as_binary"] == len(a) for r in o)))
cli = {"straight": [], "straight-1px": []}
for line in open(work + "/cli.txt"):
    f = line.split()
    cli[f[0]].append({k: float(v) for k, v in (x.split("=") for x in f[1:])})
kernel_ns = statistics.median(r["trace_cpu_s"] for r in o) / len(a) * 1e9
full, one = cli["straight"], cli["straight-1px"]
per_ray = sorted((f["cpu_s"] - p["cpu_s"]) / f["rays"] * 1e9 for f, p in zip(full, one))
trace_ns = sorted(f["trace_ms"] / f["rays"] * 1e6 for f in full)
print("CLI, one thread, same mesh and camera (512², %d rays, %d hits, %d shadow rays): whole process %.2f s CPU at 512², %.2f s at 1 px" % (
    full[0]["rays"], full[0]["hits"], full[0]["secondary_rays"], statistics.median(f["cpu_s"] for f in full), statistics.median(p["cpu_s"] for p in one)))
print("  per ray: CPU(512²) − CPU(1 px) = %.0f ns (min %.0f, max %.0f); 'trace' stage (wall) %.0f ns (min %.0f, max %.0f); BLAS kernel alone (ClosestHit, CPU) %.0f ns" % (
    statistics.median(per_ray), per_ray[0], per_ray[-1], statistics.median(trace_ns), trace_ns[0], trace_ns[-1], kernel_ns))
print("  ratios to the kernel: whole per-ray CPU %.2f×, trace stage %.2f×" % (statistics.median(per_ray) / kernel_ns, statistics.median(trace_ns) / kernel_ns))
p2 = [{k: float(v) for k, v in (x.split("=") for x in line.split()[1:])} for line in open(work + "/pass2.txt")]
def p2med(key): v = sorted(r[key] for r in p2); return "%.2f (min %.2f, max %.2f)" % (statistics.median(v), v[0], v[-1])
print("Pass-2 in one process (one thread, CPU time, best of 5 frames; %d camera rays, %d shadow rays): frame %s ns per camera ray, %s without shadow rays; kernel %s ns per camera ray, its shadow rays %.4f s" % (
    p2[0]["camera_rays"], p2[0]["shadow_rays"], p2med("frame_ns_per_ray"), p2med("frame_no_shadows_ns_per_ray"), p2med("kernel_ns_per_ray"),
    statistics.median(r["kernel_shadow_cpu_s"] for r in p2)))
print("  frame / kernel on the camera rays %s; without shadow rays %s; like for like (frame / kernel on camera and shadow rays) %s" % (
    p2med("ratio"), p2med("ratio_no_shadows"), p2med("ratio_like_for_like")))
imports = {}
for line in open(work + "/import.txt"):
    f = dict(x.split("=") for x in line.split()[1:])
    imports.setdefault(f["file"], []).append(f)
for name, rs in imports.items():
    first = sorted(float(r["first_mb_per_s"]) for r in rs); warm = sorted(float(r["warm_mb_per_s"]) for r in rs)
    print("import %s (%.1f MB, %s triangles, CPU time): first import of a process %.1f MB/s (min %.1f, max %.1f), later imports %.1f MB/s (min %.1f, max %.1f)" % (
        name, int(rs[0]["bytes"]) / 1e6, rs[0]["triangles"], statistics.median(first), first[0], first[-1], statistics.median(warm), warm[0], warm[-1]))
PY
