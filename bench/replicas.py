#!/usr/bin/env python3
"""How far replicas scale (docs/engine.md, "Replicas"): one total budget of collisions on the Fig. 2
scene split over R = 1, 2, 4, 8, 16 replicas on 2 threads (automatic warm-up, from the command line):
the longest warm-up's share of a replica's time, the pooled relative error of q_outer (the same at every
run: same seeds), the wall time (the faster of two passes, R = 1 ... 16 then back) and the wall-clock
efficiency 1 / (error^2 wall) relative to R = 2. The speed-up and the merge's cost as ratios
in one process: bench_replicas_ab.

usage: /usr/bin/python3 bench/replicas.py [quick|full]   (needs the release build)"""
import json
import os
import subprocess
import sys
import tempfile
import time

import h5py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
G = os.path.join(ROOT, "build", "release", "app", "granflux")
SCENE = os.path.join(ROOT, "examples", "fig2.toml")
MODE = sys.argv[1] if len(sys.argv) > 1 else "quick"
if MODE not in ("quick", "full"):
    sys.exit(__doc__)
TOTAL = 8_000_000 if MODE == "quick" else 32_000_000
tmp = tempfile.mkdtemp(prefix="granflux-replicas-")


def simulate(name, *args):
    out = os.path.join(tmp, name + ".h5")
    t0 = time.perf_counter()
    p = subprocess.run([G, "simulate", SCENE, "-o", out, "--json", *args], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(p.stderr)
    return json.loads(p.stdout), wall, out


print(f"# {TOTAL} collisions split over R replicas on 2 threads")
print("R  collisions_per_replica  warmup_share  wall_s  q_outer_rel_error  efficiency_vs_R2")
REPLICAS = (1, 2, 4, 8, 16)
rows, walls = {}, {R: [] for R in REPLICAS}
for R in REPLICAS + tuple(reversed(REPLICAS)):
    j, wall, out = simulate(f"s{R}", "--replicas", str(R), "--threads", "2", "--set",
                            f"simulation.collisions={TOTAL // R}")
    with h5py.File(out) as f:
        g = f["/observables/global/q_outer"]
        rel = g["error"][0] / abs(g["value"][0])
    rows[R] = (j["warmup_duration"] / (j["time"] / R), rel)
    walls[R].append(wall)
eff2 = 1 / (rows[2][1] ** 2 * min(walls[2]))
for R in REPLICAS:
    share, rel = rows[R]
    wall = min(walls[R])
    print(f"{R:2d}  {TOTAL // R:22d}  {share:12.3f}  {wall:6.2f}  {rel:17.5f}  {1 / (rel ** 2 * wall) / eff2:16.2f}")
