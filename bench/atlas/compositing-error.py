#!/usr/bin/env python3
"""Throat compositing's error against per-ray continuation (docs/VALIDATION.md, "Atlas compositing").

Renders SCENE twice with ./xprimeray (A: atlas.compositing=perRay with the scene's passage, B: the given --set
overrides, by default atlas.compositing=film), reads the linear PFM images and the A render's universe AOV, and prints
the RMSE of the linear radiance over all pixels and over the pixels whose ray passed a throat in A (universe ≠ 0 or B
composited), with the largest difference and the share of those pixels off by more than 0.05.
Usage: bench/atlas/compositing-error.py SCENE [--b KEY=VALUE ...] [--a KEY=VALUE ...] [--size WxH]
"""
import argparse, math, os, struct, subprocess, sys, tempfile

def read_pfm(path):
    with open(path, "rb") as f:
        kind = f.readline().strip()
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = f.read()
    fmt = ("<" if scale < 0 else ">") + "f" * (w * h * 3)
    values = struct.unpack(fmt, data[: w * h * 12])
    # PFM rows run bottom to top.
    rows = [values[(h - 1 - y) * w * 3:(h - y) * w * 3] for y in range(h)]
    return w, h, [v for row in rows for v in row]

def read_npy_u8(path):
    with open(path, "rb") as f:
        data = f.read()
    header_len = struct.unpack("<H", data[8:10])[0]
    return list(data[10 + header_len:])

def main():
    p = argparse.ArgumentParser()
    p.add_argument("scene")
    p.add_argument("--a", action="append", default=[])
    p.add_argument("--b", action="append", default=[])
    p.add_argument("--size", default=None)
    args = p.parse_args()
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    cli = os.path.join(root, "xprimeray")
    b_sets = args.b or ["atlas.compositing=film"]
    with tempfile.TemporaryDirectory() as work:
        def render(name, sets, aovs):
            cmd = [cli, "render", args.scene, "-q", "-o", f"{work}/{name}.png", "--linear", f"{work}/{name}.pfm"]
            if args.size:
                w, h = args.size.split("x"); cmd += ["--width", w, "--height", h]
            for s in sets: cmd += ["--set", s]
            for a in aovs: cmd += ["--aov", f"{a}={work}/{name}-{a}.npy"]
            subprocess.run(cmd, check=True)
        render("a", args.a, ["universe"])
        render("b", b_sets, ["termination"])
        w, h, a = read_pfm(f"{work}/a.pfm")
        _, _, b = read_pfm(f"{work}/b.pfm")
        universe = read_npy_u8(f"{work}/a-universe.npy")
        termination = read_npy_u8(f"{work}/b-termination.npy")
    sq_all = sq_throat = 0.0; n_throat = 0; worst = 0.0; off = 0
    for i in range(w * h):
        d2 = sum((a[3 * i + c] - b[3 * i + c]) ** 2 for c in range(3)) / 3
        sq_all += d2
        if universe[i] != 0 or termination[i] == 9:
            n_throat += 1; sq_throat += d2
            d = max(abs(a[3 * i + c] - b[3 * i + c]) for c in range(3))
            worst = max(worst, d); off += d > 0.05
    print(f"{args.scene} {w}x{h}: A {' '.join(args.a) or 'scene'} vs B {' '.join(b_sets)}")
    print(f"RMSE all pixels {math.sqrt(sq_all / (w * h)):.4g}; through a throat ({n_throat} pixels, {100 * n_throat / (w * h):.1f} %): "
          f"RMSE {math.sqrt(sq_throat / max(1, n_throat)):.4g}, max {worst:.3g}, {100 * off / max(1, n_throat):.1f} % off by > 0.05")

if __name__ == "__main__":
    main()
