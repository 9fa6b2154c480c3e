#!/usr/bin/env python3
"""Outputs of two granflux builds, bit for bit: runs one fixed set of commands (solve, scan, simulate
plain / all observers / target, compare, fit, optimise-bc, design, closures --against, a 2-point
sweep) with each binary into its own directory, then compares every HDF5 dataset and attribute byte
for byte and every --json output with its timing keys left out. For refactors that must not change
results.

    /usr/bin/python3 bench/output_diff.py OLD_GRANFLUX NEW_GRANFLUX [--work DIR] [--files-only]

Exit 0 when nothing differs, 1 with one line per difference.
"""
import argparse
import json
import pathlib
import subprocess
import sys

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENE = str(ROOT / "examples" / "fig2.toml")
SHORT = ["--set", "simulation.collisions=300000"]
# Keys whose values are clocks, not results (paths are compared with each side's directory made neutral).
VOLATILE = ("seconds", "per_second", "elapsed", "date", "hostname")

SWEEP = """[sweep]
scene = "{scene}"
run = ["simulate", "solve"]
threads = 1
[grid]
"system.alpha" = [0.9, 0.95]
"simulation.collisions" = [200000]
"""


def commands(d):
    run, full = f"{d}/run.h5", f"{d}/run_all.h5"
    return [
        ("solve", ["solve", SCENE, "-o", f"{d}/solve.h5", "--json"]),
        ("scan", ["solve", SCENE, "-o", f"{d}/scan.h5", "--scan", "system.alpha=0.99:0.8:4", "--json"]),
        ("simulate", ["simulate", SCENE, "-o", run, *SHORT, "--json"]),
        ("simulate_all", ["simulate", SCENE, "-o", full, *SHORT, "--set", 'measure.observers="all"', "--json"]),
        ("simulate_target", ["simulate", SCENE, "-o", f"{d}/run_target.h5", "--set", "simulation.collisions=2000000",
                             "--set", 'measure.target="pressure"', "--set", "measure.target_rel_error=0.01", "--json"]),
        ("compare", ["compare", run, "--closure", "jenkins-richman", "--closure", "garzo-dufty", "-o",
                     f"{d}/compare.h5", "--json"]),
        ("compare_measured", ["compare", run, "--closure", "jenkins-richman", "--set", 'boundary.family="measured"',
                              "--json"]),
        ("fit", ["fit", run, "-o", f"{d}/fit.h5", "--json"]),
        ("optimise_bc", ["optimise-bc", run, "--family", "flux-efficiency", "-o", f"{d}/bc.h5", "--json"]),
        ("design", ["design", SCENE, "--target", "T0=0.01", "--json"]),
        ("closures", ["closures", "--against", run, full, "--json"]),
        ("sweep", ["sweep", f"{d}/sweep.toml", "--json"]),
    ]


def strip(obj):
    if isinstance(obj, dict):
        return {k: strip(v) for k, v in obj.items() if not any(w in k.lower() for w in VOLATILE)}
    if isinstance(obj, list):
        return [strip(v) for v in obj]
    return obj


def neutral(v, d):
    """Strings with this side's directory made neutral; JSON strings stripped of their timing keys."""
    if isinstance(v, bytes):
        v = v.decode()
    if isinstance(v, str):
        v = v.replace(str(d), "WORK")
        try:
            return json.dumps(strip(json.loads(v)), sort_keys=True)
        except (json.JSONDecodeError, TypeError):
            return v
    if isinstance(v, dict):
        return {k: neutral(x, d) for k, x in v.items()}
    if isinstance(v, list):
        return [neutral(x, d) for x in v]
    return v


def run_all(granflux, d):
    d.mkdir(parents=True, exist_ok=True)
    (d / "sweep.toml").write_text(SWEEP.format(scene=SCENE))
    out = {}
    for name, args in commands(str(d)):
        r = subprocess.run([granflux, *args], capture_output=True, text=True, timeout=900)
        try:
            out[name] = (r.returncode, neutral(strip(json.loads(r.stdout)), d) if r.stdout.strip() else None)
        except json.JSONDecodeError:
            out[name] = (r.returncode, r.stdout)
    return out


def h5_items(path, d):
    items = {}

    def value(v):
        if isinstance(v, (str, bytes)):
            return neutral(v, d)
        if isinstance(v, np.ndarray) and v.dtype.kind in "SO":
            return [neutral(x, d) for x in v.ravel().tolist()]
        return np.asarray(v)

    def visit(name, obj):
        for k, v in obj.attrs.items():
            if not any(w in k.lower() for w in VOLATILE):
                items[f"{name}@{k}"] = value(v)
        if isinstance(obj, h5py.Dataset) and not any(w in name.lower() for w in VOLATILE):
            items[name] = value(obj[()])

    with h5py.File(path, "r") as f:
        for k, v in f.attrs.items():
            items[f"/@{k}"] = value(v)
        f.visititems(visit)
    return items


def same(a, b):
    if not isinstance(a, np.ndarray) or not isinstance(b, np.ndarray):
        return a == b
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind in "SUO" or b.dtype.kind in "SUO":
        return a.shape == b.shape and all(x == y for x, y in zip(a.ravel().tolist(), b.ravel().tolist()))
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--work", default="/tmp/granflux_output_diff")
    ap.add_argument("--files-only", action="store_true", help="compare the files of a previous run again")
    a = ap.parse_args()
    work = pathlib.Path(a.work)
    res = {"old": {}, "new": {}} if a.files_only else {
        side: run_all(exe, work / side) for side, exe in (("old", a.old), ("new", a.new))}
    diffs = []
    for name in res["old"]:
        if res["old"][name] != res["new"][name]:
            diffs.append(f"{name}: --json or exit code differs")
            if "-v" in sys.argv:
                print(res["old"][name], "\n", res["new"][name])
    for p in sorted((work / "old").rglob("*.h5")):
        q = work / "new" / p.relative_to(work / "old")
        if not q.exists():
            diffs.append(f"{p.relative_to(work / 'old')}: missing in new")
            continue
        A, B = h5_items(p, work / "old"), h5_items(q, work / "new")
        for k in sorted(set(A) | set(B)):
            if k in ("/program@command", "/scene@path") or k.startswith("/program"):
                continue
            if k not in A or k not in B or not same(A[k], B[k]):
                diffs.append(f"{p.relative_to(work / 'old')}: {k}")
    files = len(list((work / "old").rglob("*.h5")))
    for line in diffs:
        print(line)
    print(f"{len(res['old'])} commands, {files} HDF5 files: {len(diffs)} differences")
    sys.exit(1 if diffs else 0)


if __name__ == "__main__":
    main()
