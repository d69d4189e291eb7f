#!/usr/bin/env python3
"""Writes torus.glb: a small glTF 2.0 torus (ring in the XY plane, facing +Z) for the demo scene.

Standard library only, so the asset is reproducible anywhere: python3 make_torus_glb.py
"""
import json
import math
import struct

MAJOR, MINOR = 0.45, 0.16   # ring radius and tube radius, metres
RING, TUBE = 32, 12         # segments around the ring and around the tube


def build():
    positions, normals, indices = [], [], []
    for i in range(RING + 1):
        u = 2 * math.pi * i / RING
        for j in range(TUBE + 1):
            v = 2 * math.pi * j / TUBE
            n = (math.cos(v) * math.cos(u), math.cos(v) * math.sin(u), math.sin(v))
            c = (MAJOR * math.cos(u), MAJOR * math.sin(u), 0.0)
            positions.append(tuple(c[k] + MINOR * n[k] for k in range(3)))
            normals.append(n)
    row = TUBE + 1
    for i in range(RING):
        for j in range(TUBE):
            a, b = i * row + j, (i + 1) * row + j
            # Counter-clockwise seen from outside the tube (glTF's front face).
            indices += [a, b, b + 1, a, b + 1, a + 1]
    return positions, normals, indices


def main():
    positions, normals, indices = build()
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    nor = b"".join(struct.pack("<3f", *n) for n in normals)
    idx = b"".join(struct.pack("<H", i) for i in indices)
    idx += b"\0" * (-len(idx) % 4)
    blob = pos + nor + idx
    lo = [min(p[k] for p in positions) for k in range(3)]
    hi = [max(p[k] for p in positions) for k in range(3)]
    gltf = {
        "asset": {"version": "2.0", "generator": "xPRIMEray make_torus_glb.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "Torus", "mesh": 0}],
        "meshes": [{"name": "Torus", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": "Gold", "pbrMetallicRoughness": {"baseColorFactor": [0.95, 0.65, 0.15, 1.0]}}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos), "byteLength": len(nor), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos) + len(nor), "byteLength": 2 * len(indices), "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": len(normals), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        ],
    }
    js = json.dumps(gltf, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(blob), 0x004E4942) + blob
    with open("torus.glb", "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body)


if __name__ == "__main__":
    main()
