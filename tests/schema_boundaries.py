#!/usr/bin/env python3
"""ajv and `orchidc check` agree at every limit the schema states.

usage: schema_boundaries.py ORCHIDC SCHEMA.json VALIDATE_SCHEMA_JS WORKDIR

For each limited field below, documents at the limit, just inside and just outside are
written, validated by ajv (tests/validator/validate-schema.js, one run for all) and
checked by `orchidc check` (exit 0 or 65); each case passes when ajv's verdict, the
reader's and the one expected here are the same. The limits come from
src/document/format_limits.h and read_limits.h through the schema; the expected
verdicts are written out here, as the README states them, so that a limit moved in one
place fails this test.

Fields covered: name (characters, not bytes; empty; control characters), component id
(length, characters), arrange's sepal and petal ids (room for -right and -mirror),
layer 0..15 (and whole numbers), ripple count 0..64 and height >= 0, labellum depth 0..1, detail > 0, fold
and crease angle, rotate yaw and pitch -360..360, arrange sepals and petals 0..180,
fold arc and rigidity 0..1, law, a fold's angle or drag, modifier across (0, 1)
exclusive, across curve x -1..1, along t 0..1, modifier point counts and forms, stroke
point counts (outline 3, axis/left/right 2, profile 3, crease line 2 to 256), an
outline in 1 to 64 open strokes of 2 points at least (and never strokes and points mixed),
components 1..256, material colour pattern, materials not read yet (texture, bump,
pattern), units, format, kind, snap's type, unknown keys.

Not covered, because the schema cannot state them: coordinates within a kilometre of
the origin (the bound depends on the document's units), an outline's distinct points,
self-crossings and area, whether an outline's strokes join into one loop (gaps past 2%
of its diagonal, three ends meeting, separate loops: join_outline_test covers them), a
detail too fine for the outline's size (the flower's point budget), the ids operations
name existing, and the 2,000,000-point stroke limit (a document at it is 30 MB;
field_reader_test covers it).
"""
import copy
import json
import os
import re
import subprocess
import sys

ORCHIDC, SCHEMA, VALIDATE, WORK = sys.argv[1:5]

MITTEN = [[0, 0], [6, -0.5], [11, 0.5], [13, 5], [13.5, 12], [13, 20], [11, 26], [7, 29], [2, 29.5], [-3, 28],
          [-6, 24], [-7, 18], [-7.5, 14], [-10, 16.5], [-14, 18.5], [-17, 17.5], [-17.5, 14.5], [-15, 10.5],
          [-11, 6], [-8, 2.5], [-4, 0.5]]

BASE = {
    "format": "orchid/1", "name": "boundaries", "units": "mm", "head": [0, 0],
    "components": [
        {"id": "mitten", "kind": "cutout", "snap": False, "outline": MITTEN, "material": {"color": "#f3e6ef"}},
        {"id": "sq", "kind": "cutout", "snap": False, "outline": [[30, 0], [50, 0], [50, 20], [30, 20]]},
        {"id": "s", "kind": "sepal", "axis": [[0, 4], [0, 22], [0, 40]],
         "left": [[0, 4], [-8, 16], [-9, 22], [-4, 36], [0, 40]],
         "right": [[0, 4], [8, 16], [9, 22], [4, 36], [0, 40]],
         "modifiers": [{"across": 0.5, "curve": [[-1, 2], [0, 0], [1, 2]]}, {"along": [[0, 0], [0.7, 3], [1, 1]]}]},
        {"id": "p", "kind": "petal", "axis": [[-3, 1], [-20, 5], [-36, 5]],
         "left": [[-3, 1], [-10, 10], [-22, 15], [-32, 12], [-36, 5]],
         "right": [[-3, 1], [-12, -2], [-24, -5], [-33, -2], [-36, 5]]},
        {"id": "lip", "kind": "labellum", "ripple": {"height": 1.2, "count": 10},
         "profile": [[-8, -3], [-8, -12], [-3, -19], [0, -20], [3, -19], [8, -12], [8, -3]]},
    ],
    "operations": [
        {"fold": {"component": "mitten", "at": [-14, 15], "angle": 70}},
        {"crease": {"component": "sq", "line": [[29, 10], [51, 10]], "side": [40, 15], "angle": 30}},
        {"rotate": {"component": "lip", "yaw": 10, "pitch": -15}},
        {"arrange": {"sepal": "s", "petal": "p", "sepals": 125, "petals": 80}},
    ],
}
COMP = {"mitten": 0, "sq": 1, "s": 2, "p": 3, "lip": 4}
OP = {"fold": 0, "crease": 1, "rotate": 2, "arrange": 3}

cases = []  # (field, description, document, expected valid)


def case(field, what, expected, edit):
    doc = copy.deepcopy(BASE)
    edit(doc)
    cases.append((field, what, doc, expected))


def component(name, key, value):
    return lambda d: d["components"][COMP[name]].__setitem__(key, value)


def operation(kind, key, value):
    return lambda d: d["operations"][OP[kind]][kind].__setitem__(key, value)


def renamed(old, new):
    """Every use of component `old` renamed `new`."""
    def edit(d):
        d["components"][COMP[old]]["id"] = new
        for op in d["operations"]:
            body = next(iter(op.values()))
            for k in ("component", "sepal", "petal"):
                if body.get(k) == old:
                    body[k] = new
    return edit


def document_key(key, value):
    return lambda d: d.__setitem__(key, value)


case("base", "the base document", True, lambda d: None)
# name: 1 to 128 characters (code points), no control characters
for text, ok, what in [("n" * 128, True, "128 ASCII"), ("n" * 129, False, "129 ASCII"),
                       ("é" * 128, True, "128 é (256 bytes)"), ("é" * 129, False, "129 é"),
                       ("é" * 65, True, "65 é (130 bytes)"), ("🌸" * 128, True, "128 astral (512 bytes)"),
                       ("🌸" * 129, False, "129 astral"), ("n", True, "1"), ("", False, "empty"),
                       ("a\u0007b", False, "a BEL"), ("a\u001fb", False, "U+001F"), ("a\u007fb", False, "DEL"),
                       ("a b", True, "a space")]:
    case("name", what, ok, document_key("name", text))
# ids: [A-Za-z0-9_-]{1,64}
for text, ok, what in [("x" * 64, True, "64"), ("x" * 65, False, "65"), ("", False, "empty"),
                       ("a b", False, "a space"), ("a.b", False, "a dot"), ("é", False, "non-ASCII"),
                       ("A-z_0", True, "every class")]:
    case("id", what, ok, renamed("lip", text))
# arrange's ids leave room for SEPAL-right and PETAL-mirror
case("arrange sepal id", "58", True, renamed("s", "s" * 58))
case("arrange sepal id", "59", False, renamed("s", "s" * 59))
case("arrange petal id", "57", True, renamed("p", "p" * 57))
case("arrange petal id", "58", False, renamed("p", "p" * 58))
# layer 0..15, whole
for v, ok in [(0, True), (15, True), (16, False), (-1, False), (1.5, False), (7.0, True)]:
    case("layer", repr(v), ok, component("mitten", "layer", v))
# ripple count 0..64 whole, height >= 0
for v, ok in [(0, True), (64, True), (65, False), (-1, False), (2.5, False)]:
    case("ripple count", repr(v), ok, component("lip", "ripple", {"height": 1, "count": v}))
for v, ok in [(0, True), (-0.01, False)]:
    case("ripple height", repr(v), ok, component("lip", "ripple", {"height": v, "count": 4}))
# a profile labellum's depth 0..1
for v, ok in [(0, True), (1, True), (0.5, True), (-0.01, False), (1.01, False), ("deep", False)]:
    case("labellum depth", repr(v), ok, component("lip", "depth", v))
# detail > 0
for v, ok in [(0.5, True), (0, False), (-1, False)]:
    case("detail", repr(v), ok, component("mitten", "detail", v))
# angles
for kind in ("fold", "crease"):
    for v, ok in [(360, True), (-360, True), (360.5, False), (-361, False)]:
        case(kind + " angle", repr(v), ok, operation(kind, "angle", v))
for key in ("yaw", "pitch"):
    for v, ok in [(360, True), (-360, True), (360.01, False), (-360.01, False)]:
        case("rotate " + key, repr(v), ok, operation("rotate", key, v))
for key in ("sepals", "petals"):
    for v, ok in [(0, True), (180, True), (-1, False), (180.5, False)]:
        case("arrange " + key, repr(v), ok, operation("arrange", key, v))
# fold arc and rigidity 0..1, law, angle or drag
for key in ("arc", "rigidity"):
    for v, ok in [(0, True), (1, True), (-0.01, False), (1.01, False)]:
        case("fold " + key, repr(v), ok, operation("fold", key, v))
for v, ok in [("linear", True), ("isometric", True), ("cubic", False)]:
    case("fold law", v, ok, operation("fold", "law", v))
case("fold angle or drag", "drag only", True,
     lambda d: d["operations"][0].__setitem__("fold", {"component": "mitten", "at": [-14, 15], "drag": [3, -2]}))
case("fold angle or drag", "both", False, operation("fold", "drag", [3, -2]))
case("fold angle or drag", "neither",
     False, lambda d: d["operations"][0].__setitem__("fold", {"component": "mitten", "at": [-14, 15]}))


def modifiers(value):
    return component("s", "modifiers", value)


# modifiers: across in (0, 1), curve x in [-1, 1], along t in [0, 1], at least 2 points
for v, ok in [(0.001, True), (0.999, True), (0, False), (1, False)]:
    case("modifier across", repr(v), ok, modifiers([{"across": v, "curve": [[-1, 1], [1, 1]]}]))
for xs, ok, what in [((-1, 1), True, "-1 and 1"), ((-1.01, 1), False, "-1.01"), ((-1, 1.01), False, "1.01")]:
    case("modifier curve x", what, ok, modifiers([{"across": 0.5, "curve": [[xs[0], 1], [0, 0], [xs[1], 1]]}]))
for ts, ok, what in [((0, 1), True, "0 and 1"), ((-0.01, 1), False, "-0.01"), ((0, 1.01), False, "1.01")]:
    case("modifier along t", what, ok, modifiers([{"along": [[ts[0], 0], [0.5, 1], [ts[1], 0]]}]))
case("modifier points", "curve of 2", True, modifiers([{"across": 0.5, "curve": [[-1, 1], [1, 1]]}]))
case("modifier points", "curve of 1", False, modifiers([{"across": 0.5, "curve": [[0, 1]]}]))
case("modifier points", "along of 1", False, modifiers([{"along": [[0.5, 1]]}]))
case("modifier points", "a point of 3 numbers", False, modifiers([{"along": [[0, 0, 1], [1, 1]]}]))
case("modifier form", "across alone", False, modifiers([{"across": 0.5}]))
case("modifier form", "along and across", False, modifiers([{"across": 0.5, "along": [[0, 0], [1, 1]]}]))
case("modifier form", "all three", False,
     modifiers([{"across": 0.5, "curve": [[-1, 1], [1, 1]], "along": [[0, 0], [1, 1]]}]))
# stroke point counts
case("outline points", "3", True, component("sq", "outline", [[30, 0], [50, 0], [40, 20]]))
case("outline points", "2", False, component("sq", "outline", [[30, 0], [50, 0]]))
for key in ("axis", "left", "right"):
    case(key + " points", "1", False, component("s", key, [[0, 4]]))
case("axis points", "2", True, component("s", "axis", [[0, 4], [0, 40]]))
case("profile points", "3", True, component("lip", "profile", [[-8, -3], [0, -20], [8, -3]]))
case("profile points", "2", False, component("lip", "profile", [[-8, -3], [8, -3]]))
# an outline in open strokes: 1 to 64 of them, each of 2 points at least, never mixed with points
def square_strokes(n):
    """The square sq (20 by 20 at x 30) in n straight strokes of equal length round it."""
    def at(t):  # the point t along the perimeter from (30, 0), counter-clockwise
        side, u = divmod(t, 20)
        return [[30 + u, 0], [50, u], [50 - u, 20], [30, 20 - u]][int(side) % 4]
    return [[at(80 * i / n), at(80 * (i + 1) / n)] for i in range(n)]


case("outline strokes", "2", True, component("sq", "outline", [[[30, 0], [50, 0], [50, 20]], [[30, 0], [30, 20], [50, 20]]]))
case("outline strokes", "1 closed", True, component("sq", "outline", [[[30, 0], [50, 0], [50, 20], [30, 20], [30, 0]]]))
case("outline strokes", "64", True, component("sq", "outline", square_strokes(64)))
case("outline strokes", "65", False, component("sq", "outline", square_strokes(65)))
case("outline strokes", "a stroke of 1 point", False,
     component("sq", "outline", [[[30, 0], [50, 0], [50, 20]], [[50, 20], [30, 20], [30, 0]], [[30, 0]]]))
case("outline strokes", "a stroke and a point", False, component("sq", "outline", [[[30, 0], [50, 0], [50, 20]], [30, 20]]))
case("outline strokes", "a point and a stroke", False,
     component("sq", "outline", [[30, 0], [50, 0], [[50, 20], [30, 20], [30, 0]]]))
case("outline strokes", "none", False, component("sq", "outline", []))
case("crease line points", "2", True, operation("crease", "line", [[29, 10], [51, 10]]))
case("crease line points", "1", False, operation("crease", "line", [[29, 10]]))
case("crease line points", "3", True, operation("crease", "line", [[29, 10], [40, 11], [51, 10]]))
case("crease line points", "256", True, operation("crease", "line", [[29 + 22 * i / 255, 10] for i in range(256)]))
case("crease line points", "257", False, operation("crease", "line", [[29 + 22 * i / 256, 10] for i in range(257)]))


def components(n):
    def edit(d):
        d["components"] = [{"id": "c%d" % i, "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]]} for i in range(n)]
        del d["operations"]
    return edit


case("components", "256", True, components(256))
case("components", "257", False, components(257))
case("components", "0", False, components(0))
# colour
for v, ok in [("#abc", True), ("#ABCDEF", True), ("#abcd", False), ("#abcdeg", False), ("abcdef", False),
              ("#abc\n", False), ("", False)]:
    case("material color", repr(v), ok, component("mitten", "material", {"color": v}))
for key, value in [("texture", "t.png"), ("bump", {"from": "texture"}), ("pattern", {"type": "veins"})]:
    case("material " + key, "not read yet", False, component("mitten", "material", {key: value}))
# enums, types and keys
for key, value, ok in [("units", "cm", True), ("units", "inch", False), ("format", "orchid/2", False)]:
    case(key, repr(value), ok, document_key(key, value))
case("kind", "'tepal'", False, component("mitten", "kind", "tepal"))
case("snap", "'yes'", False, component("mitten", "snap", "yes"))
case("unknown key", "'colour'", False, component("mitten", "colour", "#fff"))
case("head", "3 numbers", False, document_key("head", [0, 0, 0]))

os.makedirs(WORK, exist_ok=True)
files = []
for i, (field, what, doc, expected) in enumerate(cases):
    path = os.path.join(WORK, "case-%03d.json" % i)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, ensure_ascii=False)
    files.append(path)

ajv = subprocess.run(["node", VALIDATE, SCHEMA] + files, capture_output=True, text=True)
ajv_valid = {line.split(": valid ")[0] for line in ajv.stdout.splitlines() if re.search(r": valid orchid/1$", line)}
ajv_said = {}
for line in ajv.stdout.splitlines():
    name, _, rest = line.partition(": ")
    ajv_said.setdefault(name, rest)

failures = 0
fields = []
for path, (field, what, doc, expected) in zip(files, cases):
    if field not in fields:
        fields.append(field)
    check = subprocess.run([ORCHIDC, "check", path], capture_output=True, text=True)
    if check.returncode not in (0, 65):
        print("FAIL %s (%s): orchidc check exited %d: %s" % (field, what, check.returncode, check.stderr.strip()))
        failures += 1
        continue
    reader = check.returncode == 0
    schema = path in ajv_valid
    if reader != expected or schema != expected:
        failures += 1
        print("FAIL %s (%s): expected %s, ajv %s, reader %s" % (
            field, what, "valid" if expected else "invalid", "valid" if schema else "invalid",
            "valid" if reader else "invalid"))
        print("     ajv: %s\n     reader: %s" % (ajv_said.get(path, "")[:300], check.stderr.strip()[:300]))
print("%d cases over %d fields: %s" % (len(cases), len(fields), ", ".join(fields)))
if failures:
    print("FAIL: %d cases where ajv, the reader and the limit do not agree" % failures)
    sys.exit(1)
print("ok: ajv and orchidc check agree at every boundary")
