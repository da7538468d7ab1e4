#!/usr/bin/env python3
"""Golden-file driver: runs orchidc on every case and compares with golden/.

Cases (a document is <stem>.json, or <stem>.svg: a drawing):
  golden/samples/<stem>-expected.gltf   orchidc build samples/<stem>.json -o X.gltf
  golden/cutouts/<stem>-expected.gltf   orchidc build samples/cutouts/<stem>.json -o X.gltf
  golden/errors/<stem>-expected.txt     orchidc check tests/data/bad/<stem>.json: the exit
                                        code and every line it prints, exactly
  golden/folded/<stem>-expected.gltf    orchidc build samples/folded/<stem>.json -o X.gltf
  golden/analysis/<stem>-expected.json  orchidc analyze samples/{cutouts,folded}/<stem>.json -o X.json, exactly
                                        (and of the drawings in samples/)
  golden/analysis/<stem>-expected.svg   orchidc analyze samples/{cutouts,folded}/<stem>.json -o X.svg, exactly
  golden/renders/<stem>-expected.png    orchidc render SAMPLE --size 320x240 (three-quarter,
                                        final), compared by `orchidc compare` with its default
                                        thresholds: at most 0.2% of pixels off by more than 0.1

Comparison: byte for byte first. glTF files that differ are then compared as data:
the JSON (buffers aside) must be equal, index accessors exactly, float accessors within
TOLERANCE (1e-6: a micrometre for positions, in metres, and 1e-6 for normals and uvs),
which leaves room for floating point that differs across compilers. A difference is
printed as the JSON paths and accessors that differ, with the largest deviation, and
with `orchidc compare`'s verdict on the meshes (vertex and triangle order ignored).

  driver.py ORCHIDC ROOT            compare (exit 1 on any difference)
  driver.py ORCHIDC ROOT --update   rewrite the goldens from the current output
"""
import base64, difflib, json, os, struct, subprocess, sys, tempfile

TOLERANCE = 1e-6
ROOT = "."

# The command that makes each kind of golden output (the error goldens run `check`).
COMMANDS = {
    "gltf": ["build", "{source}", "-o", "{out}"],
    "analysis": ["analyze", "{source}", "-o", "{out}"],
    "render": ["render", "{source}", "-o", "{out}", "--size", "320x240"],
}

def load_gltf(data):
    if data[:4] == b"glTF":
        json_len = struct.unpack_from("<I", data, 12)[0]
        doc = json.loads(data[20:20 + json_len])
        rest = data[20 + json_len:]
        buffers = [rest[8:8 + struct.unpack_from("<I", rest, 0)[0]]] if rest else []
    else:
        doc = json.loads(data)
        buffers = [base64.b64decode(b["uri"].split(",", 1)[1]) for b in doc.get("buffers", [])]
    return doc, buffers

def accessor_values(doc, buffers, i):
    a = doc["accessors"][i]
    view = doc["bufferViews"][a["bufferView"]]
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[a["type"]]
    fmt = {5126: "f", 5123: "H", 5125: "I", 5121: "B"}[a["componentType"]]
    offset = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    return struct.unpack_from("<%d%s" % (a["count"] * width, fmt), buffers[view["buffer"]], offset), fmt

def json_diffs(a, b, path="", out=None):
    out = [] if out is None else out
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k == "uri" and path.startswith("/buffers"):
                continue
            if k not in a or k not in b:
                out.append(f"{path}/{k}: only in {'expected' if k in a else 'actual'}")
            else:
                json_diffs(a[k], b[k], f"{path}/{k}", out)
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            json_diffs(x, y, f"{path}/{i}", out)
    elif isinstance(a, float) or isinstance(b, float):
        if not (isinstance(a, (int, float)) and isinstance(b, (int, float)) and abs(a - b) <= TOLERANCE):
            out.append(f"{path}: expected {a!r}, got {b!r}")
    elif a != b:
        out.append(f"{path}: expected {json.dumps(a)[:80]}, got {json.dumps(b)[:80]}")
    return out

def compare_gltf(expected, actual):
    """Returns a list of differences (empty when equal within tolerance)."""
    if expected == actual:
        return []
    (de, be), (da, ba) = load_gltf(expected), load_gltf(actual)
    diffs = json_diffs(de, da)
    if diffs:
        return diffs
    for i in range(len(de.get("accessors", []))):
        ve, fmt = accessor_values(de, be, i)
        va, _ = accessor_values(da, ba, i)
        if fmt != "f":
            bad = sum(1 for x, y in zip(ve, va) if x != y)
            if bad:
                diffs.append(f"accessor {i}: {bad} of {len(ve)} indices differ")
        else:
            worst = max((abs(x - y) for x, y in zip(ve, va)), default=0.0)
            if worst > TOLERANCE:
                diffs.append(f"accessor {i}: floats differ by up to {worst:.3g} (tolerance {TOLERANCE:g})")
    return diffs

def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120, cwd=ROOT)
    return p.returncode, p.stdout

def main():
    global ROOT
    orchidc, root = os.path.abspath(sys.argv[1]), sys.argv[2]
    ROOT = root
    update = "--update" in sys.argv[3:]
    failures, count = 0, 0
    with tempfile.TemporaryDirectory() as tmp:
        cases = []
        def stems(folder):  # documents (JSON, or SVG drawings), not operations files
            return sorted((f.rsplit(".", 1)[0], f) for f in os.listdir(os.path.join(root, folder))
                          if f.endswith((".json", ".svg")) and not f.endswith(".ops.json"))
        for folder, case in (("samples", "samples"), ("samples/cutouts", "cutouts"), ("samples/folded", "folded")):
            for stem, name in stems(folder):
                cases.append(("gltf", stem, f"{folder}/{name}", f"golden/{case}/{stem}-expected.gltf"))
        for folder in ("samples", "samples/cutouts", "samples/folded"):
            for stem, name in stems(folder):
                if folder == "samples" and name.endswith(".json"):
                    continue  # the species' analyses are the cutouts' and folded samples' own; drawings get theirs
                for ext in ("json", "svg"):
                    cases.append(("analysis", stem, f"{folder}/{name}", f"golden/analysis/{stem}-expected.{ext}"))
        for folder in ("samples", "samples/cutouts", "samples/folded"):
            for stem, name in stems(folder):
                cases.append(("render", stem, f"{folder}/{name}", f"golden/renders/{stem}-expected.png"))
        for stem, name in stems("tests/data/bad"):
            cases.append(("error", stem, f"tests/data/bad/{name}", f"golden/errors/{stem}-expected.txt"))
        for kind, stem, source, golden in cases:
            count += 1
            if kind in COMMANDS:
                out = os.path.join(tmp, stem + "-" + os.path.basename(golden).replace("-expected", ""))
                code, log = run([orchidc] + [a.format(source=source, out=out) for a in COMMANDS[kind]])
                if code != 0:
                    print(f"FAIL {golden}: orchidc {COMMANDS[kind][0]} exited {code}\n{log.decode()}")
                    failures += 1
                    continue
                actual = open(out, "rb").read()
            else:
                code, log = run([orchidc, "check", source])
                actual = f"exit {code}\n".encode() + log
            path = os.path.join(root, golden)
            if update:
                os.makedirs(os.path.dirname(path), exist_ok=True)
                if not os.path.exists(path) or open(path, "rb").read() != actual:
                    open(path, "wb").write(actual)
                    print(f"updated {golden}")
                continue
            if not os.path.exists(path):
                print(f"FAIL {golden}: missing (scripts/update-golden makes it)")
                failures += 1
                continue
            expected = open(path, "rb").read()
            if kind == "gltf":
                diffs = compare_gltf(expected, actual)
                if diffs:  # and what `orchidc compare` makes of the meshes, vertex order aside
                    code, log = run([orchidc, "compare", path, out])
                    diffs.append("orchidc compare: " + log.decode().strip())
            elif kind == "render":
                diffs = []
                if expected != actual:
                    diff_png = os.path.join(tmp, stem + "-diff.png")
                    code, log = run([orchidc, "compare", path, out, "--diff", diff_png])
                    if code != 0:
                        keep = os.path.join(os.path.dirname(orchidc), "golden-diffs")
                        os.makedirs(keep, exist_ok=True)
                        for f in (out, diff_png):
                            if os.path.exists(f):
                                os.replace(f, os.path.join(keep, os.path.basename(f)))
                        diffs = [log.decode().strip(), f"actual and difference images kept in {keep}/"]
            elif kind == "analysis":
                diffs = [] if expected == actual else list(difflib.unified_diff(
                    expected.decode().splitlines(), actual.decode().splitlines(), "expected", "actual", lineterm="", n=1))
            else:
                diffs = [] if expected == actual else [
                    "expected:\n" + expected.decode(errors="replace") + "got:\n" + actual.decode(errors="replace")]
            if diffs:
                failures += 1
                print(f"FAIL {golden}")
                for d in diffs[:12]:
                    print("  " + d)
                if len(diffs) > 12:
                    print(f"  ... and {len(diffs) - 12} more")
            else:
                print(f"ok   {golden}" + ("" if expected == actual else " (equal within tolerance)"))
    if not update:
        print(f"{count - failures} passed, {failures} failed")
    return 1 if failures else 0

if __name__ == "__main__":
    sys.exit(main())
