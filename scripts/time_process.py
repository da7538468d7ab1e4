#!/usr/bin/env python3
"""Whole-process timings: `orchidc build SAMPLE -o X.glb` against `assimp info X.glb`
(the time a real importer takes merely to read the result), interleaved, 31 runs each;
prints the medians and their ratio. Also times a do-nothing process (`true`) as the floor.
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
    samples = sys.argv[1:] or [os.path.join(ROOT, "samples", "cutout-flower.json"),
                               os.path.join(ROOT, "samples", "cutouts", "mitten.json")]
    with tempfile.TemporaryDirectory() as tmp:
        for sample in samples:
            glb = os.path.join(tmp, "out.glb")
            build = [ORCHIDC, "build", sample, "-o", glb]
            read = ["assimp", "info", glb]
            clock(build), clock(read)  # warm the page cache
            t_build, t_read, t_true = [], [], []
            for _ in range(RUNS):
                t_build.append(clock(build))
                t_read.append(clock(read))
                t_true.append(clock(["true"]))
            b, r, t = (statistics.median(x) * 1000 for x in (t_build, t_read, t_true))
            print(f"{os.path.relpath(sample, ROOT)}: orchidc build {b:.1f} ms, assimp info {r:.1f} ms, "
                  f"ratio {b / r:.2f} (a do-nothing process: {t:.1f} ms); medians of {RUNS}")

if __name__ == "__main__":
    main()
