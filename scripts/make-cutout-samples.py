#!/usr/bin/env python3
"""Writes the test shapes of samples/cutouts/ (millimetres, like real petals).

The shapes are drawn once and committed; this script only records how, so that a
shape can be redrawn on purpose. Points are rounded to 0.1 mm, as from a tablet.
"""
import json, math, os, sys

def ring(fn, n):
    return [fn(2 * math.pi * i / n) for i in range(n)]

def rounded(points):
    return [[round(x, 1) + 0.0, round(y, 1) + 0.0] for x, y in points]

def polar(r_of_t, n, cx=0.0, cy=0.0):
    return ring(lambda t: (cx + r_of_t(t) * math.cos(t), cy + r_of_t(t) * math.sin(t)), n)

SHAPES = {}

def shape(name, description, points, detail):
    SHAPES[name] = (description, rounded(points), detail)

# Convex: an oval petal 36 x 16 mm, and a rounded hexagon.
shape("oval", "convex: an oval petal 36 mm long and 16 mm wide",
      ring(lambda t: (18 * math.cos(t), 8 * math.sin(t)), 72), 1.0)
shape("hexagon", "convex: a regular hexagon 30 mm across, straight edges and sharp corners",
      ring(lambda t: (15 * math.cos(t), 15 * math.sin(t)), 6), 1.0)
# Several lobes and deep concavities.
shape("trefoil", "three lobes with deep concavities between them, 40 mm across",
      polar(lambda t: 12 + 8 * math.cos(3 * t), 120), 1.0)
shape("star", "a five-pointed star, 44 mm across, with deep reflex corners",
      [((20 if i % 2 == 0 else 8) * math.cos(math.pi / 2 + math.pi * i / 5),
        (20 if i % 2 == 0 else 8) * math.sin(math.pi / 2 + math.pi * i / 5)) for i in range(10)], 1.0)
shape("mitten", "a mitten: a palm and a thumb with a deep notch between them, 30 mm tall",
      [(0, 0), (6, -0.5), (11, 0.5), (13, 5), (13.5, 12), (13, 20), (11, 26), (7, 29), (2, 29.5), (-3, 28),
       (-6, 24), (-7, 18), (-7.5, 14), (-10, 16.5), (-14, 18.5), (-17, 17.5), (-17.5, 14.5), (-15, 10.5),
       (-11, 6), (-8, 2.5), (-4, 0.5)], 0.8)
shape("dumbbell", "two round lobes joined by a narrow neck, 50 mm long",
      [(x, y) for (x, y) in
       [(15 + 10 * math.cos(t), 10 * math.sin(t)) for t in [math.pi + 0.2 + (2 * math.pi - 0.4) * k / 40 for k in range(41)]] +
       [(-15 + 10 * math.cos(t), 10 * math.sin(t)) for t in [0.2 + (2 * math.pi - 0.4) * k / 40 for k in range(41)]]], 1.0)
# Long and thin.
shape("ribbon", "long and thin: a strap 60 mm long and 3 mm wide, gently curved",
      [(x, 2 * math.sin(x / 20)) for x in [i * 2.0 for i in range(31)]] +
      [(x, 3 + 2 * math.sin(x / 20)) for x in [60 - i * 2.0 for i in range(31)]], 0.5)
shape("blade", "long and thin: a leaf blade 70 mm long tapering to sharp points",
      ring(lambda t: (35 * math.cos(t), 4 * math.sin(t) * math.sqrt(abs(math.sin(t)))), 90), 0.8)

def main(out_dir):
    os.makedirs(out_dir, exist_ok=True)
    for name, (description, points, detail) in SHAPES.items():
        doc = {"format": "orchid/1", "name": name, "units": "mm", "head": [0, 0],
               "components": [{"id": name, "kind": "cutout", "detail": detail, "snap": False,
                               "outline": points}]}
        text = json.dumps(doc, indent=None, separators=(", ", ": "))
        # One point per line would be long; keep the document readable: one key per line.
        text = (text.replace('{"format"', '{\n  "format"').replace(', "components": [', ',\n  "components": [\n    ')
                .replace(', "outline": ', ',\n      "outline": ').replace("}]}", "}\n  ]\n}\n"))
        with open(os.path.join(out_dir, name + ".json"), "w") as f:
            f.write(text)
        print(f"{name}: {len(points)} points, {description}")

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "samples", "cutouts"))
