#!/usr/bin/env python3
"""Side-by-side Tier-2 benchmark against GYOTO (Debian's gyoto-bin), run by run.sh.

Scene: Kerr a = 0.9, ZAMO at r = 100 M, inclination 80 deg, 28 deg pinhole field, 128x128, thin disk 6-20 M.
Both codes run as whole processes on ONE pinned CPU (taskset -c $CPU), one thread each, in interleaved rounds (the
order rotates every round), the CLI as shipped (TieredCompilation off, Release). Reported per code: whole-process
wall time (median and min over rounds), its CPU time (user + sys of the process, which excludes time other jobs held
the core), and the code's own render-stage figure (GYOTO's "Raytraced ... in T s"; our stats' trace stage).
Stop condition: both stop a photon at the first step beyond r = 200 M moving outwards (GYOTO: ThinDisk RMax 200 and
rr > rr_prev in Photon::hit; ours: escapeRadius 200, r > previous r); the script measures GYOTO's actual escape
radii from its ImpactCoords output. Accuracy: compare.py, each code against a tight-tolerance reference in its own
chart (GYOTO: Boyer-Lindquist; xPRIMEray's "Kerr": Kerr-Schild), with a fixed orientation convention."""
import json, os, re, statistics, subprocess, sys, tempfile, time

here = os.path.dirname(os.path.abspath(__file__))
cli, cpu, rounds = sys.argv[1], os.environ.get("CPU", "0"), int(os.environ.get("ROUNDS", "5"))
native = sys.argv[2] if len(sys.argv) > 2 else None  # the Native AOT CLI (XPRIMERAY_NATIVE=1 ./xprimeray builds it)
work = tempfile.mkdtemp(prefix="xprimeray-gyoto-")
scene = json.load(open(os.path.join(here, "kerr-disk-128.json")))

def write_scene(name, **metric):
    s = json.loads(json.dumps(scene))
    for k in ("tolerance", "maxStepFraction"):
        if metric.get(k, 0) is None: s["metric"].pop(k, None); metric.pop(k)
    s["metric"].update(metric)
    path = os.path.join(work, name + ".json")
    json.dump(s, open(path, "w"), indent=1)
    return path

bench = os.path.join(here, "kerr-disk-128.json")
defaults = write_scene("defaults", tolerance=None, maxStepFraction=None)
ref_ks = write_scene("ref-ks", tolerance=1e-11)
ref_bl = write_scene("ref-bl", type="KerrBL", tolerance=1e-11)

def run(argv):
    """Runs one pinned process; returns (wall s, cpu s, stdout+stderr)."""
    t0 = time.perf_counter()
    p = subprocess.Popen(["taskset", "-c", cpu] + argv, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (p.returncode, " ".join(argv), out.decode(errors="replace")))
    return wall, usage.ru_utime + usage.ru_stime, out.decode(errors="replace")

def ours(path, tag, exe=None):
    stats = os.path.join(work, tag + ".stats.json")
    wall, cpu_s, _ = run([exe or cli, "render", path, "-o", os.path.join(work, tag + ".png"), "--linear", os.path.join(work, tag + ".pfm"),
                          "--threads", "1", "--stats", stats, "-q"])
    d = json.load(open(stats))
    return wall, cpu_s, d["stage_ms"]["trace"] / 1e3, d["counters"]["steps"]

def gyoto():
    wall, cpu_s, out = run(["gyoto", "-T1", os.path.join(here, "kerr-disk-128.xml"), "!" + os.path.join(work, "gyoto.fits")])
    m = re.search(r"photons in ([0-9.eE+-]+)\s*s", out)
    return wall, cpu_s, float(m.group(1)) if m else float("nan"), 0

# References (not timed) and GYOTO's actual escape radii.
for path, tag in ((ref_bl, "ref-bl"), (ref_ks, "ref-ks")): ours(path, tag)
codes = {"gyoto": gyoto, "ours-bench": lambda: ours(bench, "ours-bench"), "ours-defaults": lambda: ours(defaults, "ours-defaults")}
if native:
    codes["native-bench"] = lambda: ours(bench, "native-bench", native)
    codes["native-defaults"] = lambda: ours(defaults, "native-defaults", native)
results = {k: [] for k in codes}
names = list(codes)
for r in range(rounds):
    for k in names[r % len(names):] + names[:r % len(names)]:
        results[k].append(codes[k]())

def med(k, i): return statistics.median(x[i] for x in results[k])
def low(k, i): return min(x[i] for x in results[k])
load = open("/proc/loadavg").read().split()[:3]
model = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
version = subprocess.run(["gyoto", "--version"], capture_output=True, text=True).stdout.split()[1]
print("machine: %d cores, %s; %s; load %s; pinned to CPU %s; %d interleaved rounds" % (
    os.cpu_count(), model, time.strftime("%Y-%m-%d", time.gmtime()), " ".join(load), cpu, rounds))
label = {"gyoto": "gyoto %s (KerrBL, RKF78, defaults)" % version,
         "ours-bench": "xprimeray (DOPRI5 tol 1e-5, step <= 1.0 r)",
         "ours-defaults": "xprimeray (defaults: tol 1e-8, step <= 0.3 r)",
         "native-bench": "xprimeray native AOT (tol 1e-5, step <= 1.0 r)",
         "native-defaults": "xprimeray native AOT (defaults)"}
print("%-48s %22s %10s %18s %10s" % ("", "whole process s", "cpu s", "render stage s", "steps"))
for k in names:
    print("%-48s %10.3f (min %.3f) %10.3f %10.3f (min %.3f) %10d" % (
        label[k], med(k, 0), low(k, 0), med(k, 1), med(k, 2), low(k, 2), results[k][0][3]))
for k in names[1:]:
    print("speed-up of %s over gyoto: whole process %.1fx (cpu %.1fx); render stage alone %.1fx; %.0f geodesic steps/s/core" % (
        k, med("gyoto", 0) / med(k, 0), med("gyoto", 1) / med(k, 1), med("gyoto", 2) / med(k, 2), results[k][0][3] / med(k, 2)))

# GYOTO's stop radius, from the coordinates it stores for escaping photons (ImpactCoords, 8 more values after impact).
xml = open(os.path.join(here, "kerr-disk-128.xml")).read().replace("<Quantities> Intensity </Quantities>", "<Quantities> ImpactCoords </Quantities>")
open(os.path.join(work, "impact.xml"), "w").write(xml)
run(["gyoto", "-T1", os.path.join(work, "impact.xml"), "!" + os.path.join(work, "impact.fits")])
sys.path.insert(0, here)
from compare import read_fits_hdus
dims, v = next((d, v) for _, d, v in read_fits_hdus(os.path.join(work, "impact.fits")) if len(d) == 3 and d[0] == 16)
radii = [v[p * 16 + 9] for p in range(dims[1] * dims[2]) if v[p * 16] > 1e300 and v[p * 16 + 8] < 1e300]
print("stop condition: gyoto stopped %d escaping photons at r = %.3f..%.3f M; xprimeray's escapeRadius is 200 M" % (
    len(radii), min(radii), max(radii)))

sys.exit(subprocess.call([sys.executable, os.path.join(here, "compare.py"), os.path.join(work, "gyoto.fits"),
                          os.path.join(work, "ref-bl.pfm"), os.path.join(work, "ref-ks.pfm"),
                          "xprimeray (bench settings)=" + os.path.join(work, "ours-bench.pfm"),
                          "xprimeray (defaults)=" + os.path.join(work, "ours-defaults.pfm")]))
