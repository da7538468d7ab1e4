#!/usr/bin/env python3
"""Checks on what Inkscape made of the SVGs `orchidc convert` writes (tests/inkscape_test.sh).

usage: inkscape_check.py DIR NAME...

For each NAME, in one process (Python's start-up is most of the cost):
  DIR/NAME.png decodes and is not blank: at least 0.2% of its pixels are drawn
    (alpha > 0, or not the first pixel's colour when it has no alpha);
  DIR/NAME-saved.svg (the drawing as Inkscape saved it) keeps DIR/NAME.svg's layers
    (their labels, in order), every component group's id and data-orchid-* attributes,
    every stroke's data-orchid-stroke under its component, the root's data-orchid-*
    attributes and the operations in <metadata>.
Prints "ok   NAME: ..." or "FAIL NAME: ..." for each check.
"""
import json
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

INKSCAPE = "{http://www.inkscape.org/namespaces/inkscape}"
SVG = "{http://www.w3.org/2000/svg}"


def png_pixels(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(colour)
    if channels is None or depth not in (8, 16) or interlace:
        raise SystemExit(f"{path}: PNG colour type {colour}, depth {depth}, interlace {interlace} not handled")
    bpp = channels * depth // 8
    stride = width * bpp
    raw = zlib.decompress(idat)
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, bpp, channels, rows


def check_png(path):
    width, height, bpp, channels, rows = png_pixels(path)
    first = rows[0][:bpp]
    drawn = 0
    for row in rows:
        for x in range(0, len(row), bpp):
            px = row[x:x + bpp]
            if channels in (2, 4):
                drawn += px[-bpp // channels:] != bytes(bpp // channels)  # alpha > 0
            else:
                drawn += px != first
    share = drawn / (width * height)
    if share < 0.002:
        raise SystemExit(f"{path}: blank ({drawn} of {width}x{height} pixels drawn)")
    return f"Inkscape's PNG is {width}x{height}, {100 * share:.1f}% of it drawn"


def orchid(e):
    return {k: v for k, v in e.attrib.items() if k.startswith("data-orchid-")}


def summary(path):
    root = ET.parse(path).getroot()
    layers, components, strokes = [], {}, {}
    for e in root.iter():
        if e.get(INKSCAPE + "groupmode") == "layer":
            layers.append(e.get(INKSCAPE + "label"))
        if e.get("data-orchid-kind"):
            attrs = orchid(e)
            if "data-orchid-modifiers" in attrs:
                attrs["data-orchid-modifiers"] = json.loads(attrs["data-orchid-modifiers"])
            components[e.get("id")] = attrs
            for s in e.iter():
                if s.get("data-orchid-stroke"):
                    strokes.setdefault(e.get("id"), []).append(s.get("data-orchid-stroke"))
    ops = [json.loads(m.text) for m in root.iter(SVG + "metadata") if (m.text or "").strip().startswith("{")]
    return {"root": orchid(root), "layers": layers, "components": components, "strokes": strokes, "ops": ops}


def check_svg(written, saved):
    a, b = summary(written), summary(saved)
    wrong = [k for k in a if a[k] != b[k]]
    if wrong:
        raise SystemExit(f"Inkscape lost or changed the {', '.join(wrong)}: " +
                         "; ".join(f"{k} written {json.dumps(a[k])[:200]}, saved {json.dumps(b[k])[:200]}" for k in wrong))
    return (f"saved by Inkscape, it keeps its {len(a['layers'])} layers, {len(a['components'])} components, "
            f"{sum(map(len, a['strokes'].values()))} strokes and {sum(len(o['operations']) for o in a['ops'])} operations")


def report(name, check, *paths):
    try:
        print(f"ok   {name}: {check(*paths)}")
    except (SystemExit, OSError, ET.ParseError, ValueError, KeyError, TypeError, struct.error, zlib.error) as e:
        print(f"FAIL {name}: {e}".replace("\n", " "))


if __name__ == "__main__":
    folder = sys.argv[1]
    for name in sys.argv[2:]:
        report(name, check_png, f"{folder}/{name}.png")
        report(name, check_svg, f"{folder}/{name}.svg", f"{folder}/{name}-saved.svg")
