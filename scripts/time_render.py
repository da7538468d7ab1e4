#!/usr/bin/env python3
"""The price of orchidc's lighting: POV-Ray rendering the scene orchidc writes for a
sample at 800 x 600, final quality, against a bare mesh2 scene with the same camera and
triangles (one point light, plain pigments), with the same POV-Ray options, in the same
run, interleaved; medians of RUNS. Prints both and their ratio.
"""
import os, statistics, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POV_SCENE = os.path.join(ROOT, "build", "tests", "bench", "pov_scene")
RUNS = 5
# The options orchidc passes for --quality final (src/render/povray.cpp).
FLAGS = ["-D", "+FN", "+W800", "+H600", "-J", "-V", "+Q9", "+A0.05", "+AM2", "+R3"]

def render(scene, tmp):
    env = dict(os.environ, HOME=os.path.join(tmp, "home"))
    start = time.perf_counter()
    subprocess.run(["povray", "+I" + scene, "+O" + os.path.join(tmp, "out.png")] + FLAGS, cwd=tmp, env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - start

def main():
    sample = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "samples", "cutout-flower.json")
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(os.path.join(tmp, "home", ".povray", "3.7"))
        open(os.path.join(tmp, "home", ".povray", "3.7", "povray.conf"), "w").close()
        full, bare = os.path.join(tmp, "full.pov"), os.path.join(tmp, "bare.pov")
        subprocess.run([POV_SCENE, sample, full], check=True)
        subprocess.run([POV_SCENE, sample, bare, "--bare"], check=True)
        t_full, t_bare = [], []
        for _ in range(RUNS):
            t_full.append(render(full, tmp))
            t_bare.append(render(bare, tmp))
        f, b = statistics.median(t_full), statistics.median(t_bare)
        print(f"{os.path.relpath(sample, ROOT)} at 800x600, final: orchidc's scene {f:.2f} s, bare mesh2 scene "
              f"{b:.2f} s, ratio {f / b:.2f}; medians of {RUNS}")

if __name__ == "__main__":
    main()
