#!/usr/bin/python3
"""Both halves of 'what accuracy costs in time' side by side, from bench/accuracy_cost.sh's files:
continuum error against solver time, simulation error bars against CPU time (with 1/sqrt(t)), and the
stripe width's bias against its noise. usage: plot_accuracy_cost.py DIR OUT.png"""
import csv
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

d = sys.argv[1]
fig, (a, b, c) = plt.subplots(1, 3, figsize=(13, 4))
rows = list(csv.DictReader(open(d + "/solver.csv")))
for case in sorted({r["case"] for r in rows}):
    for method, mark in (("global", "o-"), ("shooting", "s--")):
        pts = [r for r in rows if r["case"] == case and r["method"] == method]
        if pts:
            a.loglog([float(r["median_seconds"]) for r in pts], [float(r["error"]) for r in pts], mark, ms=3,
                     label=f"{case[:18]} {method}")
a.set_xlabel("solver CPU time [s]"), a.set_ylabel("true relative error"), a.set_title("continuum", fontsize=9)
a.legend(fontsize=6), a.grid(alpha=0.3, which="both")
s = np.loadtxt(d + "/simulation.txt", skiprows=1, ndmin=2)
cpu, q, qe, k, ke = s[:, 1], s[:, 2], s[:, 3], s[:, 4], s[:, 5]
b.loglog(cpu, qe / np.abs(q), "o-", label="q_x outer quarters")
b.loglog(cpu, ke / np.abs(k), "s-", label="kappa (jackknife)")
for y in (qe / np.abs(q), ke / np.abs(k)):
    b.loglog(cpu, y[-1] * np.sqrt(cpu[-1] / cpu), "k:", lw=0.8)
b.set_xlabel("simulation CPU time [s]"), b.set_ylabel("relative error bar"), b.set_title("simulation (dotted: 1/sqrt(t))", fontsize=9)
b.legend(fontsize=7), b.grid(alpha=0.3, which="both")
t = np.loadtxt(d + "/stripes.txt", skiprows=1, ndmin=2)
ref = t[0, 1]
c.errorbar(t[:, 0], (t[:, 1] - ref) / ref, yerr=t[:, 2] / ref, fmt="o-", capsize=2)
c.axhline(0, color="0.6", lw=0.6)
c.set_xlabel("stripe width dx"), c.set_ylabel("q_outer relative to dx = %g" % t[0, 0])
c.set_title("stripe width: bias against noise (8e6 collisions)", fontsize=9)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
