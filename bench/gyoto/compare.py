#!/usr/bin/env python3
"""Compares a GYOTO FITS intensity image with xPRIMEray PFM renders (no numpy needed).

Usage: compare.py GYOTO.fits OURS.pfm REFERENCE.pfm
Disk masks: GYOTO intensity > 0, xPRIMEray linear luminance > 0 (black background, no stars). GYOTO's screen
orientation differs from ours by a flip/rotation, so the GYOTO mask is aligned with the best of the 8 dihedral
transforms. Accuracy = pixels whose mask differs from REFERENCE (xPRIMEray at a tight tolerance). The intensity
correlation is Pearson's r on pixels both call disk (emission models differ: only a sanity check)."""
import math, struct, sys

def read_fits(path):
    data = open(path, "rb").read()
    header, off = {}, 0
    while True:
        block = data[off:off + 2880]; off += 2880
        done = False
        for i in range(0, 2880, 80):
            card = block[i:i + 80].decode("ascii")
            if card.startswith("END"):
                done = True; break
            if "=" in card[:10]:
                header[card[:8].strip()] = card[10:].split("/")[0].strip()
        if done: break
    w, h = int(header["NAXIS1"]), int(header["NAXIS2"])
    assert header["BITPIX"] == "-64"
    vals = struct.unpack(">%dd" % (w * h), data[off:off + 8 * w * h])
    return w, h, [list(vals[j * w:(j + 1) * w]) for j in range(h)]  # FITS rows run bottom to top

def read_pfm(path):
    data = open(path, "rb").read()
    parts, off = [], 0
    while len(parts) < 4:
        end = data.index(b"\n", off) if len(parts) != 1 else data.index(b"\n", off)
        parts.extend(data[off:end].split()); off = end + 1
    kind, w, h, scale = parts[0], int(parts[1]), int(parts[2]), float(parts[3])
    ch = 3 if kind == b"PF" else 1
    fmt = ("<" if scale < 0 else ">") + "%df" % (w * h * ch)
    vals = struct.unpack(fmt, data[off:off + 4 * w * h * ch])
    rows = []
    for j in range(h):  # PFM rows run bottom to top
        row = vals[j * w * ch:(j + 1) * w * ch]
        rows.append([0.2126 * row[i * ch] + 0.7152 * row[i * ch + 1] + 0.0722 * row[i * ch + 2] if ch == 3 else row[i]
                     for i in range(w)])
    return w, h, rows

def transforms(img):
    n = len(img)
    t = img
    for _ in range(4):
        yield t
        yield [row[::-1] for row in t]
        t = [[t[n - 1 - i][j] for i in range(n)] for j in range(n)]  # rotate 90°

def mask(img): return [[1 if v > 0 else 0 for v in row] for row in img]

def mismatch(a, b): return sum(x != y for ra, rb in zip(a, b) for x, y in zip(ra, rb))

def main():
    _, _, gy = read_fits(sys.argv[1])
    _, _, ours = read_pfm(sys.argv[2])
    _, _, ref = read_pfm(sys.argv[3])
    ref_m, ours_m = mask(ref), mask(ours)
    best = min(transforms(gy), key=lambda t: mismatch(mask(t), ref_m))
    gy_m = mask(best)
    disk = sum(map(sum, ref_m))
    both = [(g, o) for rg, ro, rm1, rm2 in zip(best, ours, gy_m, ours_m) for g, o, m1, m2 in zip(rg, ro, rm1, rm2) if m1 and m2]
    n = len(both)
    mg = sum(g for g, _ in both) / n; mo = sum(o for _, o in both) / n
    cov = sum((g - mg) * (o - mo) for g, o in both)
    r = cov / math.sqrt(sum((g - mg) ** 2 for g, _ in both) * sum((o - mo) ** 2 for _, o in both))
    union = sum(a or b for ra, rb in zip(gy_m, ours_m) for a, b in zip(ra, rb))
    print("reference disk pixels: %d" % disk)
    print("gyoto disk pixels: %d, mismatch vs reference: %d" % (sum(map(sum, gy_m)), mismatch(gy_m, ref_m)))
    print("xprimeray disk pixels: %d, mismatch vs reference: %d" % (sum(map(sum, ours_m)), mismatch(ours_m, ref_m)))
    print("gyoto vs xprimeray mask IoU: %.4f; intensity correlation on shared disk pixels: %.4f" % (n / union, r))

if __name__ == "__main__":
    main()
