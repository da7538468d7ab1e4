#!/usr/bin/env python3
"""Whole-process timings: `orchidc build SAMPLE -o X.glb` against `assimp info X.glb`
(the time a real importer takes merely to read the result), interleaved, 31 runs each;
prints the medians and their ratio. Also times a build to .pov, a do-nothing process
(`true`) as the floor, and `orchidc compare` of two PNGs, which loads OpenImageIO: the
start-up that builds to .glb and .pov do not pay.
"""
import os, statistics, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ORCHIDC = os.path.join(ROOT, "build", "orchidc")
RUNS = 31

def clock(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - start

def main():
    samples = sys.argv[1:] or [os.path.join(ROOT, "samples", name) for name in (
        "phalaenopsis.json", "cattleya.json", "paphiopedilum.json", "cutout-flower.json", "cutouts/mitten.json")]
    with tempfile.TemporaryDirectory() as tmp:
        for sample in samples:
            glb = os.path.join(tmp, "out.glb")
            build = [ORCHIDC, "build", sample, "-o", glb]
            read = ["assimp", "info", glb]
            clock(build), clock(read)  # warm the page cache
            pov = [ORCHIDC, "build", sample, "-o", os.path.join(tmp, "out.pov")]
            t_build, t_read, t_true, t_pov = [], [], [], []
            for _ in range(RUNS):
                t_build.append(clock(build))
                t_read.append(clock(read))
                t_true.append(clock(["true"]))
                t_pov.append(clock(pov))
            b, r, t, p = (statistics.median(x) * 1000 for x in (t_build, t_read, t_true, t_pov))
            print(f"{os.path.relpath(sample, ROOT)}: orchidc build -o .glb {b:.1f} ms, assimp info {r:.1f} ms, "
                  f"ratio {b / r:.2f}; build -o .pov {p:.1f} ms (a do-nothing process: {t:.1f} ms); medians of {RUNS}")
        png = os.path.join(ROOT, "golden", "renders", "mitten-expected.png")
        if os.path.exists(png):
            compare = [ORCHIDC, "compare", png, png]
            version = [ORCHIDC, "--version"]
            clock(compare)
            t_cmp = [clock(compare) for _ in range(RUNS)]
            t_ver = [clock(version) for _ in range(RUNS)]
            c, v = statistics.median(t_cmp) * 1000, statistics.median(t_ver) * 1000
            print(f"orchidc compare of two small PNGs (loads OpenImageIO): {c:.1f} ms; orchidc --version: {v:.1f} ms")

if __name__ == "__main__":
    main()
