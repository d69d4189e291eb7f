#!/usr/bin/env python3
"""How the cost of a render grows with pixels, geodesic steps, triangles, fields and threads.

Usage: python3 bench/scaling/run.py [OUTDIR]   (env: CPU=core for the one-thread series, default 0; REPEATS, default 3)
Builds the CLI (Release), renders generated variants of bundled scenes as fresh processes, and writes OUTDIR/scaling.csv
and OUTDIR/scaling.svg (one log-log panel per series, no plotting library needed). One-thread series run pinned to one
CPU; each point is the median of REPEATS processes. Reported per point: the render stage (`trace` in the stats file),
the BLAS build stage, and the whole process (wall). The scenes are written to OUTDIR; nothing in the repository changes."""
import json, math, os, statistics, subprocess, sys, time

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
out = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "bench", "scaling", "out"))
cpu, repeats = os.environ.get("CPU", "0"), int(os.environ.get("REPEATS", "3"))
os.makedirs(out, exist_ok=True)
subprocess.run(["dotnet", "build", os.path.join(root, "src", "Cli"), "-c", "Release", "-v", "q", "-nologo"], check=True, stdout=subprocess.DEVNULL)
cli = os.path.join(root, "src", "Cli", "bin", "Release", "net10.0", "xprimeray")

def load_scene(name):
    text = "\n".join(l for l in open(os.path.join(root, "scenes", name)) if not l.lstrip().startswith("//"))
    return json.loads(text)

def write(name, scene):
    path = os.path.join(out, name + ".json")
    json.dump(scene, open(path, "w"), indent=1)
    return path

def render(path, threads=1, pin=True):
    stats = os.path.join(out, "stats.json")
    argv = [cli, "render", path, "-o", os.path.join(out, "frame.png"), "--threads", str(threads), "--stats", stats, "-q"]
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        subprocess.run((["taskset", "-c", cpu] if pin else []) + argv, check=True)
        wall = time.perf_counter() - t0
        d = json.load(open(stats))
        samples.append((d["stage_ms"].get("trace", 0.0), d["stage_ms"].get("blas", 0.0), wall * 1e3, d["counters"].get("steps", 0)))
    return [statistics.median(s[i] for s in samples) for i in range(4)]

def torus_obj(path, n_major, n_minor, R=1.0, r=0.35):
    with open(path, "w") as f:
        for i in range(n_major):
            for j in range(n_minor):
                u, v = 2 * math.pi * i / n_major, 2 * math.pi * j / n_minor
                f.write("v %.6f %.6f %.6f\n" % ((R + r * math.cos(v)) * math.cos(u), r * math.sin(v), (R + r * math.cos(v)) * math.sin(u)))
        for i in range(n_major):
            for j in range(n_minor):
                a, b = i * n_minor + j + 1, ((i + 1) % n_major) * n_minor + j + 1
                c, d = ((i + 1) % n_major) * n_minor + (j + 1) % n_minor + 1, i * n_minor + (j + 1) % n_minor + 1
                f.write("f %d %d %d\nf %d %d %d\n" % (a, b, c, a, c, d))
    return 2 * n_major * n_minor

rows = []
kerr = json.load(open(os.path.join(root, "bench", "gyoto", "kerr-disk-128.json")))
for px in (64, 128, 256, 512):
    s = json.loads(json.dumps(kerr)); s["camera"]["resolution"] = [px, px]
    rows.append(("pixels (Kerr disk, 1 thread)", px * px) + tuple(render(write("kerr-%d" % px, s))))
for tol in (1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10):
    s = json.loads(json.dumps(kerr)); s["metric"]["tolerance"] = tol
    r = render(write("kerr-tol-%g" % tol, s))
    rows.append(("geodesic steps (Kerr 128², tolerance 1e-5..1e-10)", r[3]) + tuple(r))
for k in (8, 16, 32, 64, 128, 256):
    tris = torus_obj(os.path.join(out, "torus-%d.obj" % k), 4 * k, k)
    s = {"format": "xprimeray-scene/1", "name": "torus-%d" % tris,
         "camera": {"position": [0, 1.5, 3.5], "lookAt": [0, 0, 0], "fovY": 40, "resolution": [256, 256]},
         "meshes": {"torus": {"file": os.path.join(out, "torus-%d.obj" % k)}},
         "objects": [{"name": "torus", "type": "mesh", "mesh": "torus"}],
         "background": {"type": "solid", "color": [0, 0, 0]}}
    rows.append(("triangles (straight rays, 256², 1 thread)", tris) + tuple(render(write("torus-%d" % k, s))))
lens = load_scene("luneburg.json")
for n in (1, 2, 4, 8):
    s = json.loads(json.dumps(lens))
    base = s["fields"][0]
    s["fields"] = [dict(base, name="lens%d" % i, transform={"position": [(i - (n - 1) / 2) * 2.2 * base.get("rOuter", 1), 0, 0]}) for i in range(n)]
    s["camera"]["resolution"] = [256, 144]
    rows.append(("fields (Luneburg lenses in a row, 256x144, 1 thread)", n) + tuple(render(write("lenses-%d" % n, s))))
default = load_scene("default.json")
for t in sorted({1, 2, os.cpu_count() or 1}):
    rows.append(("threads (default scene, unpinned)", t) + tuple(render(os.path.join(root, "scenes", "default.json"), threads=t, pin=False)))

with open(os.path.join(out, "scaling.csv"), "w") as f:
    f.write("series,x,trace_ms,blas_ms,process_ms,steps\n")
    for r in rows: f.write('"%s",%g,%.2f,%.2f,%.1f,%d\n' % r)

series = []
for r in rows:
    if not series or series[-1][0] != r[0]: series.append((r[0], []))
    series[-1][1].append(r[1:])
W, H, pad = 360, 240, 46
svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="10">' % (2 * W, H * ((len(series) + 1) // 2))]
for k, (name, pts) in enumerate(series):
    ox, oy = (k % 2) * W, (k // 2) * H
    xs = [p[0] for p in pts]; ys = [v for p in pts for v in (p[1], p[3]) if v > 0]
    lx = lambda x: ox + pad + (W - 2 * pad) * (math.log(x) - math.log(min(xs))) / max(1e-9, math.log(max(xs)) - math.log(min(xs)))
    ly = lambda y: oy + H - pad - (H - 2 * pad) * (math.log(y) - math.log(min(ys))) / max(1e-9, math.log(max(ys)) - math.log(min(ys)))
    svg.append('<text x="%d" y="%d" font-weight="bold">%s</text>' % (ox + 8, oy + 16, name))
    svg.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#999"/>' % (ox + pad, oy + pad, W - 2 * pad, H - 2 * pad))
    for idx, color, label in ((1, "#c0392b", "render stage"), (3, "#2c3e50", "whole process")):
        p = [(lx(q[0]), ly(q[idx])) for q in pts if q[idx] > 0]
        svg.append('<polyline fill="none" stroke="%s" stroke-width="1.5" points="%s"/>' % (color, " ".join("%.1f,%.1f" % c for c in p)))
        for c in p: svg.append('<circle cx="%.1f" cy="%.1f" r="2" fill="%s"/>' % (c[0], c[1], color))
        svg.append('<text x="%d" y="%d" fill="%s">%s</text>' % (ox + pad + 4, oy + pad + 12 + 12 * (idx // 2), color, label))
    svg.append('<text x="%d" y="%d">x: %g..%g (log)   y: %.0f..%.0f ms (log)</text>' % (ox + pad, oy + H - 14, min(xs), max(xs), min(ys), max(ys)))
svg.append("</svg>")
open(os.path.join(out, "scaling.svg"), "w").write("\n".join(svg))
print("machine: %d cores; %s; load %s" % (os.cpu_count(), time.strftime("%Y-%m-%dT%H:%MZ", time.gmtime()), " ".join(open("/proc/loadavg").read().split()[:3])))
for r in rows: print("%-52s x=%-9g render %9.1f ms  blas %7.1f ms  process %8.1f ms  steps %d" % r)
print("wrote", os.path.join(out, "scaling.csv"), "and", os.path.join(out, "scaling.svg"))
