#!/usr/bin/env python3
"""Writes the glTF/GLB/PNG mesh fixtures (the .obj/.mtl ones are hand-written). Standard library only, so the
fixtures are built independently of SharpGLTF, the reader under test. Run from this folder; commit the output."""
import base64, json, math, struct, zlib

def png(path, w, h, rgb):
    raw = b"".join(b"\x00" + bytes(rgb[y * w * 3:(y + 1) * w * 3]) for y in range(h))
    def chunk(t, d): return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xffffffff)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) \
        + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")
    open(path, "wb").write(data)
    return data

# 2x2 texture, top row red, green; bottom row blue, mid grey (sRGB 128).
TEX = png("tex2x2.png", 2, 2, [255, 0, 0, 0, 255, 0, 0, 0, 255, 128, 128, 128])

# Unit cube centred at the origin; the quads are split exactly as the OBJ fan split of cube.obj (first corner).
CUBE_V = [(-.5, -.5, -.5), (.5, -.5, -.5), (.5, .5, -.5), (-.5, .5, -.5), (-.5, -.5, .5), (.5, -.5, .5), (.5, .5, .5), (-.5, .5, .5)]
CUBE_QUADS = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (3, 7, 6, 2), (0, 4, 7, 3), (1, 2, 6, 5)]
CUBE_I = [i for q in CUBE_QUADS for i in (q[0], q[1], q[2], q[0], q[2], q[3])]

def f32(values): return struct.pack("<%df" % len(values), *values)
def u16(values): return struct.pack("<%dH" % len(values), *values)
def pad4(b, fill=b"\x00"): return b + fill * ((4 - len(b) % 4) % 4)

class Builder:
    def __init__(self): self.bin = b""; self.views = []; self.accessors = []
    def view(self, data):
        self.bin = pad4(self.bin)
        self.views.append({"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)})
        self.bin += data
        return len(self.views) - 1
    def vec3(self, vs, minmax=True):
        flat = [c for v in vs for c in v]
        a = {"bufferView": self.view(f32(flat)), "componentType": 5126, "count": len(vs), "type": "VEC3"}
        if minmax:
            a["min"] = [min(v[k] for v in vs) for k in range(3)]; a["max"] = [max(v[k] for v in vs) for k in range(3)]
        self.accessors.append(a); return len(self.accessors) - 1
    def vec2(self, vs):
        self.accessors.append({"bufferView": self.view(f32([c for v in vs for c in v])), "componentType": 5126, "count": len(vs), "type": "VEC2"})
        return len(self.accessors) - 1
    def idx(self, ix):
        self.accessors.append({"bufferView": self.view(u16(ix)), "componentType": 5123, "count": len(ix), "type": "SCALAR"})
        return len(self.accessors) - 1
    def doc(self, meshes, nodes, uri, extra=None):
        d = {"asset": {"version": "2.0", "generator": "xPRIMEray make_fixtures.py"}, "scene": 0,
             "scenes": [{"nodes": [i for i, n in enumerate(nodes) if not n.pop("_child", False)]}], "nodes": nodes,
             "meshes": meshes, "accessors": self.accessors, "bufferViews": self.views,
             "buffers": [{"byteLength": len(self.bin)} | ({"uri": uri} if uri is not None else {})]}
        d.update(extra or {})
        return d

def write_gltf(path, d): open(path, "w").write(json.dumps(d, indent=1) + "\n")

def data_uri(b): return "data:application/octet-stream;base64," + base64.b64encode(b).decode()

def glb(path, d, binary):
    j = pad4(json.dumps(d, separators=(",", ":")).encode(), b" ")
    b = pad4(binary)
    body = struct.pack("<II", len(j), 0x4E4F534A) + j + struct.pack("<II", len(b), 0x004E4942) + b
    data = struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body
    open(path, "wb").write(data)
    return data

RED = {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.1, 1.0]}}

# cube.gltf + cube.bin: the cube of cube.obj ([0,1]^3) as a centred cube under a node translated by 0.5.
b = Builder(); pos = b.vec3(CUBE_V); ind = b.idx(CUBE_I)
write_gltf("cube.gltf", b.doc([{"name": "cube", "primitives": [{"attributes": {"POSITION": pos}, "indices": ind, "material": 0}]}],
                              [{"name": "cube", "mesh": 0, "translation": [0.5, 0.5, 0.5]}], "cube.bin", {"materials": [RED]}))
open("cube.bin", "wb").write(b.bin)

# hierarchy.gltf (data-URI buffer): parent (T=[0,0,-5], R=90° about +Y, S=2) → child (T=[1,0,0], R=90° about +X)
# with one triangle, plus a matrix node and a LINES primitive that must be skipped.
b = Builder()
tri = b.vec3([(0, 0, 0), (1, 0, 0), (0, 1, 0)]); tri_n = b.vec3([(0, 0, 1)] * 3, minmax=False)
line = b.vec3([(0, 0, 0), (0, 0, 1)])
h = math.sqrt(0.5)
nodes = [{"name": "parent", "translation": [0, 0, -5], "rotation": [0, h, 0, h], "scale": [2, 2, 2], "children": [1, 2]},
         {"name": "child", "translation": [1, 0, 0], "rotation": [h, 0, 0, h], "mesh": 0, "_child": True},
         # column-major: x→y, y→-x, z→z (90° about +Z), translation (3, 0, 0)
         {"name": "matrixChild", "matrix": [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1], "mesh": 0, "_child": True}]
meshes = [{"name": "tri", "primitives": [{"attributes": {"POSITION": tri, "NORMAL": tri_n}},
                                         {"attributes": {"POSITION": line}, "mode": 1}]}]
d = b.doc(meshes, nodes, None)
d["buffers"][0]["uri"] = data_uri(b.bin)
write_gltf("hierarchy.gltf", d)

# Textured quad in the z = 0 plane, UV (0,0) at the top-left: quad.gltf (external PNG) and quad.glb (PNG in the BIN chunk).
QUAD_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
QUAD_UV = [(0, 1), (1, 1), (1, 0), (0, 0)]
def quad(image):
    b = Builder(); p = b.vec3(QUAD_V); uv = b.vec2(QUAD_UV); i = b.idx([0, 1, 2, 0, 2, 3])
    mat = {"name": "textured", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 1], "baseColorTexture": {"index": 0}},
           "emissiveFactor": [0.5, 0.25, 0], "emissiveTexture": {"index": 0}}
    extra = {"materials": [mat], "textures": [{"source": 0}], "images": [image(b)]}
    return b, b.doc([{"name": "quad", "primitives": [{"attributes": {"POSITION": p, "TEXCOORD_0": uv}, "indices": i, "material": 0}]}],
                    [{"name": "quad", "mesh": 0}], None, extra)
b, d = quad(lambda b: {"uri": "tex2x2.png"}); d["buffers"][0]["uri"] = data_uri(b.bin); write_gltf("quad.gltf", d)
b, d = quad(lambda b: {"bufferView": b.view(TEX), "mimeType": "image/png"}); d["buffers"][0]["byteLength"] = len(pad4(b.bin))
GLB = glb("quad.glb", d, b.bin)

# Broken files, one defect each.
open("truncated.glb", "wb").write(GLB[:len(GLB) // 2])
write_gltf("missing_buffer.gltf", json.load(open("cube.gltf")) | {"buffers": [{"byteLength": 96, "uri": "data.bin"}]})
short = json.load(open("cube.gltf")); short["buffers"][0]["uri"] = "short.bin"; write_gltf("short_buffer.gltf", short)
open("short.bin", "wb").write(b"\x00" * 10)
mt = json.load(open("quad.gltf")); mt["images"] = [{"uri": "nothere.png"}]; write_gltf("missing_texture.gltf", mt)
open("malformed.gltf", "w").write('{\n  "asset": { "version": "2.0" },\n  "nodes": [ { "name": "a" } ,, ]\n}\n')

b = Builder(); p = b.vec3([(0, 0, 0), (1, 0, 0), (0, 1, 0)]); i = b.idx([0, 1, 9])
d = b.doc([{"primitives": [{"attributes": {"POSITION": p}, "indices": i}]}], [{"mesh": 0}], None)
d["buffers"][0]["uri"] = data_uri(b.bin); write_gltf("index_out_of_range.gltf", d)

b = Builder(); p = b.vec3([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)], minmax=False)
nan_bin = bytearray(b.bin); struct.pack_into("<f", nan_bin, 3 * 4 * 2 + 4, float("nan")); b.bin = bytes(nan_bin)  # element 2, y
d = b.doc([{"primitives": [{"attributes": {"POSITION": p}}]}], [{"mesh": 0}], None)
d["buffers"][0]["uri"] = data_uri(b.bin); write_gltf("nan_vertex.gltf", d)

# degenerate.gltf: non-indexed, triangle 0 good, triangle 1 collinear, triangle 2 with a repeated corner.
b = Builder(); p = b.vec3([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 0), (1, 1, 1), (2, 2, 2), (0, 0, 0), (0, 0, 0), (1, 0, 0)])
d = b.doc([{"primitives": [{"attributes": {"POSITION": p}}]}], [{"mesh": 0}], None)
d["buffers"][0]["uri"] = data_uri(b.bin); write_gltf("degenerate.gltf", d)
