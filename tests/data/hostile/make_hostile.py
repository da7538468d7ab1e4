#!/usr/bin/env python3
"""Writes the hostile files of issue 10 beside this script (small files, so that they can
be committed; what must be big is only declared big), or, with --uri-seeds DIR, glTFs
naming the files of the fuzz target's scratch folder (tests/fuzz/fuzz_gltf.cpp) into DIR.
Run it again after changing it: the files are committed as it wrote them."""
import base64, json, os, struct, sys, zlib

HERE = os.path.dirname(os.path.abspath(__file__))
POSITIONS = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
INDICES = struct.pack("<4H", 0, 1, 2, 0)


def triangle(uri=None, **edit):
    """One triangle glTF; its buffer at `uri` (default: a data uri)."""
    data = POSITIONS + INDICES
    d = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(data), "uri": uri or "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "nodes": [{"name": "tri", "mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    for key, value in edit.items():
        value(d)
    return json.dumps(d)


def glb(json_text, bin_data, bin_length=None):
    j = json_text.encode() + b" " * (-len(json_text) % 4)
    bin_data += b"\0" * (-len(bin_data) % 4)
    chunks = struct.pack("<I4s", len(j), b"JSON") + j + struct.pack("<I4s", bin_length or len(bin_data), b"BIN\0") + bin_data
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def png(width, height, colour=2, idat=b""):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour, 0, 0, 0)) + \
        chunk(b"IDAT", zlib.compress(idat)) + chunk(b"IEND", b"")


def hostile():
    def set_(path, value):
        def f(d):
            target = d
            for k in path[:-1]:
                target = target[k]
            target[path[-1]] = value
        return f
    files = {
        "uri-passwd.gltf": triangle("../../../../../../../../etc/passwd"),
        "uri-absolute.gltf": triangle("/etc/passwd"),
        "uri-dot.gltf": triangle("."),
        "uri-percent-dotdot.gltf": triangle("%2e%2e/%2e%2e/%2e%2e/etc/passwd"),
        "uri-control.gltf": triangle("\x1b]0;owned\x07" + "A" * 2000),
        "image-passwd.gltf": triangle(images=lambda d: d.update(images=[{"uri": "../../../../etc/passwd"}])),
        "node-own-child.gltf": triangle(c=set_(["nodes", 0, "children"], [0])),
        "node-two-parents.gltf": triangle(n=lambda d: (d["nodes"].extend([{"children": [0]}, {"children": [0]}]),
                                                      d["scenes"][0].update(nodes=[1, 2]))),
        "node-listed-twice.gltf": triangle(s=set_(["scenes", 0, "nodes"], [0] * 1000)),
        "node-child-out-of-range.gltf": triangle(c=set_(["nodes", 0, "children"], [99])),
        "accessor-count-2-62.gltf": triangle(c=set_(["accessors", 0, "count"], 1 << 62)),
        "accessor-count-wraps.gltf": triangle(c=set_(["accessors", 0, "count"], 0x5555555555555556)),
        "json-too-deep.gltf": triangle()[:-1] + ', "extras": ' + "[" * 100 + "]" * 100 + "}",
        "bin-chunk-overrun.glb": glb(triangle(b=lambda d: d["buffers"][0].pop("uri")), POSITIONS + INDICES,
                                     bin_length=len(POSITIONS + INDICES) + 8),
        # fuzz_gltf found these: a vertex far away or NaN made compare's vertex hash UB
        "vertex-far-and-nan.gltf": triangle(b=lambda d: d["buffers"][0].update(
            uri="data:application/octet-stream;base64," + base64.b64encode(
                struct.pack("<9f", 3e38, -3e38, 0, float("nan"), 0, 0, 1e30, 1, float("inf")) + INDICES).decode())),
        "png-100000x100000.png": png(100000, 100000),
        "png-16385x1.png": png(16385, 1),
        "png-no-ihdr.png": b"\x89PNG\r\n\x1a\n" + b"\0\0\0\0IEND\xaeB`\x82",
    }
    for name, content in files.items():
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(content if isinstance(content, bytes) else content.encode("latin-1"))


def uri_seeds(folder):
    """glTFs naming what the fuzz target's scratch folder holds, and what it must refuse."""
    os.makedirs(folder, exist_ok=True)
    uris = ["buf.bin", "tri.bin", "sub/buf.bin", "in/fifo", "in/out.bin", "in/up.bin", "in/", ".", "..",
            "../buf.bin", "/etc/passwd", "sub%2Fbuf.bin", "%2e%2e/buf.bin", "none.bin", "secret.bin"]
    for i, uri in enumerate(uris):
        with open(os.path.join(folder, "uri-%02d.gltf" % i), "w") as f:
            f.write(triangle(uri))
        with open(os.path.join(folder, "image-%02d.gltf" % i), "w") as f:
            f.write(triangle(images=lambda d, u=uri: d.update(images=[{"uri": u}])))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--uri-seeds":
        uri_seeds(sys.argv[2])
    else:
        hostile()
