#!/usr/bin/env python3
"""Disk-mask accuracy of a GYOTO FITS image and xPRIMEray PFM renders against references (no numpy needed).

Usage: compare.py GYOTO.fits REF_BL.pfm REF_KS.pfm NAME=OURS.pfm...
Masks: GYOTO intensity > 0, xPRIMEray linear luminance > 0 (black background, no stars). Accuracy = pixels whose
mask differs from a reference: REF_BL is xPRIMEray in GYOTO's own chart (KerrBL, Boyer-Lindquist) at a tight
tolerance, REF_KS the same in Kerr-Schild, the chart xPRIMEray renders "Kerr" in. Each code is judged against the
reference in its own chart; the other column shows what a chart change alone moves.

Orientation is a stated convention, not a search: with PALN = pi and Argument = 0 (kerr-disk-128.xml), GYOTO writes
the screen's rows top row first, so its FITS rows in file order are our image's rows top to bottom (our PFM is
stored bottom to top, as PFM requires); columns run the same way. The script applies exactly that map and then checks
that no other of the 8 flips and rotations fits better: if one does, it prints ORIENTATION ERROR and exits 1 rather
than quietly aligning the images. The intensity correlation is Pearson's r on pixels both call disk (the emission
models differ: a sanity check only)."""
import math, struct, sys

def read_fits_hdus(path):
    """Every HDU of a FITS file as (header dict, axis lengths, big-endian doubles); only BITPIX -64 data is decoded."""
    data, off, hdus = open(path, "rb").read(), 0, []
    while off < len(data):
        header, done = {}, False
        while not done:
            block = data[off:off + 2880]; off += 2880
            for i in range(0, 2880, 80):
                card = block[i:i + 80].decode("ascii")
                if card.startswith("END"):
                    done = True; break
                if "=" in card[:10]:
                    header[card[:8].strip()] = card[10:].split("/")[0].strip()
        dims = [int(header["NAXIS%d" % (k + 1)]) for k in range(int(header["NAXIS"]))]
        n = 1
        for d in dims: n *= d
        n = n if dims else 0
        size = abs(int(header["BITPIX"])) // 8 * n
        values = struct.unpack(">%dd" % n, data[off:off + size]) if n and header["BITPIX"] == "-64" else ()
        hdus.append((header, dims, values))
        off += (size + 2879) // 2880 * 2880
    return hdus

def read_fits(path):
    """Primary HDU of a 2-D BITPIX -64 image; rows in file order."""
    header, dims, vals = read_fits_hdus(path)[0]
    assert header["BITPIX"] == "-64" and len(dims) >= 2, "expected a double-precision FITS image"
    w, h = dims[0], dims[1]
    return [list(vals[j * w:(j + 1) * w]) for j in range(h)]

def read_pfm(path):
    """Luminance rows top to bottom (PFM stores them bottom to top)."""
    data = open(path, "rb").read()
    parts, off = [], 0
    while len(parts) < 4:
        end = data.index(b"\n", off)
        parts.extend(data[off:end].split()); off = end + 1
    kind, w, h, scale = parts[0], int(parts[1]), int(parts[2]), float(parts[3])
    ch = 3 if kind == b"PF" else 1
    fmt = ("<" if scale < 0 else ">") + "%df" % (w * h * ch)
    vals = struct.unpack(fmt, data[off:off + 4 * w * h * ch])
    rows = []
    for j in range(h):
        row = vals[j * w * ch:(j + 1) * w * ch]
        rows.append([0.2126 * row[i * ch] + 0.7152 * row[i * ch + 1] + 0.0722 * row[i * ch + 2] if ch == 3 else row[i]
                     for i in range(w)])
    return rows[::-1]

def gyoto_as_ours(fits_rows):
    """The stated convention: GYOTO's FITS rows in file order are our rows top to bottom."""
    return fits_rows

def dihedral(img):
    n = len(img)
    t = img
    for k in range(4):
        yield "rot%d" % (90 * k), t
        yield "rot%d+mirror" % (90 * k), [row[::-1] for row in t]
        t = [[t[n - 1 - i][j] for i in range(n)] for j in range(n)]

def mask(img): return [[1 if v > 0 else 0 for v in row] for row in img]

def mismatch(a, b): return sum(x != y for ra, rb in zip(a, b) for x, y in zip(ra, rb))

def correlation(a, b):
    both = [(x, y) for ra, rb in zip(a, b) for x, y in zip(ra, rb) if x > 0 and y > 0]
    n = len(both)
    if n < 2: return float("nan")
    mx = sum(x for x, _ in both) / n; my = sum(y for _, y in both) / n
    cov = sum((x - mx) * (y - my) for x, y in both)
    return cov / math.sqrt(sum((x - mx) ** 2 for x, _ in both) * sum((y - my) ** 2 for _, y in both))

def main():
    gy = gyoto_as_ours(read_fits(sys.argv[1]))
    ref_bl, ref_ks = mask(read_pfm(sys.argv[2])), mask(read_pfm(sys.argv[3]))
    ours = [(a.split("=", 1)[0], read_pfm(a.split("=", 1)[1])) for a in sys.argv[4:]]
    gm = mask(gy)
    stated = mismatch(gm, ref_bl)
    best_name, best = min(((n, mismatch(mask(t), ref_bl)) for n, t in dihedral(gy)), key=lambda p: p[1])
    if best < stated:
        print("ORIENTATION ERROR: the stated convention leaves %d pixels different, %s leaves %d" % (stated, best_name, best))
        return 1
    print("orientation: stated convention (FITS rows in file order = our rows top to bottom); no flip or rotation fits better")
    print("reference disk pixels: BL %d, KS %d; BL vs KS references differ in %d" % (
        sum(map(sum, ref_bl)), sum(map(sum, ref_ks)), mismatch(ref_bl, ref_ks)))
    print("%-28s %8s %12s %12s %8s" % ("image", "disk px", "vs BL ref", "vs KS ref", "corr"))
    print("%-28s %8d %12d %12d %8s" % ("gyoto (KerrBL, own chart)", sum(map(sum, gm)), stated, mismatch(gm, ref_ks), "-"))
    for name, img in ours:
        m = mask(img)
        print("%-28s %8d %12d %12d %8.4f" % (name, sum(map(sum, m)), mismatch(m, ref_bl), mismatch(m, ref_ks), correlation(gy, img)))
    return 0

if __name__ == "__main__":
    sys.exit(main())
