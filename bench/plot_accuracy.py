#!/usr/bin/python3
"""Error against CPU time from bench/solver_accuracy's CSV: plot_accuracy.py CSV OUT.png"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for ax, case in zip(axes, sorted({r["case"] for r in rows}, key=lambda c: c != "fig2")):
    for method, mark in (("global", "o-"), ("shooting", "s--")):
        pts = [r for r in rows if r["case"] == case and r["method"] == method]
        if pts:
            ax.loglog([float(r["median_seconds"]) * 1e3 for r in pts], [float(r["error"]) for r in pts], mark,
                      label=method)
            for r in pts:
                ax.annotate(r["tol"], (float(r["median_seconds"]) * 1e3, float(r["error"])), fontsize=6)
    ax.set_xlabel("median solver time [ms]")
    ax.set_ylabel("max relative error of P, T(0), T(wall)")
    ax.set_title(case, fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
