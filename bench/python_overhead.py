"""What the Python module costs: granflux.solve against the C++ solve inside it, and a PythonClosure
(the numpy Jenkins-Richman) against the built-in closure, for the Fig. 2 scene at tol = 1e-6.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_overhead.py [REPEATS]

Medians of REPEATS (default 50) solves in this process, the two kinds alternating so that host noise hits
both alike. Prints one table; writes out/python_overhead.csv.
"""
import csv
import os
import statistics
import sys
import time

import numpy as np

import granflux

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples", "python"))
import jenkins_richman as jr  # noqa: E402


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 50
    scene = granflux.Scene.load(os.path.join(HERE, "..", "examples", "fig2.toml"), {"solver.tol": 1e-6})
    closure = granflux.PythonClosure(name="jr-numpy", kappa=jr.kappa, mu=jr.mu, zeta=jr.zeta, pressure=jr.pressure)
    calls = {"n": 0}

    def counted(f):
        def g(n, T, a):
            calls["n"] += 1
            return f(n, T, a)
        return g
    counting = granflux.PythonClosure(name="jr-counted", kappa=counted(jr.kappa), mu=counted(jr.mu),
                                      zeta=counted(jr.zeta), pressure=counted(jr.pressure))
    granflux.solve(scene, closure=counting)
    rows = {"builtin_wall": [], "builtin_cxx": [], "builtin_core": [], "python_wall": [], "python_cxx": []}
    for _ in range(repeats):
        t0 = time.perf_counter()
        granflux._core._solve(scene._core)  # the library's SteadySolution::solve, without the Python wrapper
        rows["builtin_core"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        a = granflux.solve(scene)
        rows["builtin_wall"].append(time.perf_counter() - t0)
        rows["builtin_cxx"].append(a.solver_seconds)
        t0 = time.perf_counter()
        b = granflux.solve(scene, closure=closure)
        rows["python_wall"].append(time.perf_counter() - t0)
        rows["python_cxx"].append(b.solver_seconds)
    med = {k: statistics.median(v) for k, v in rows.items()}
    x = np.linspace(-9.4, 9.4, 41)
    dev = max(np.max(np.abs(b.evaluate(x)[k] / a.evaluate(x)[k] - 1)) for k in ("T", "n"))
    ms = {k: 1e3 * v for k, v in med.items()}
    print(f"Fig. 2 scene, tol = 1e-6, median of {repeats} solves (ms)")
    print(f"  C++ solver (its own timer)                        {ms['builtin_cxx']:.3f}")
    print(f"  SteadySolution::solve (solver, closure, diagnostics) {ms['builtin_core']:.3f}"
          f"  ({100 * (med['builtin_core'] / med['builtin_cxx'] - 1):+.1f} % over the solver)")
    print(f"  granflux.solve                                    {ms['builtin_wall']:.3f}"
          f"  ({100 * (med['builtin_wall'] / med['builtin_core'] - 1):+.1f} % over SteadySolution::solve)")
    print(f"  granflux.solve with a PythonClosure               {ms['python_wall']:.3f}"
          f"  ({med['python_wall'] / med['builtin_wall']:.1f}x the built-in; {calls['n']} Python calls per solve;"
          f" max relative difference of T, n {dev:.1e})")
    os.makedirs("out", exist_ok=True)
    with open(os.path.join("out", "python_overhead.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "median_seconds"])
        for k, v in med.items():
            w.writerow([k, f"{v:.6e}"])


if __name__ == "__main__":
    main()
