#!/usr/bin/python3
"""What accuracy costs in time, from bench/accuracy_cost.sh's files: continuum error against solver
time, simulation error bars against CPU time (with 1/sqrt(t)), the stripe width's bias on one fixed
region against its noise, and a closure verdict's kappa resolution against the simulation's CPU time.
usage: plot_accuracy_cost.py DIR OUT.png"""
import csv
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

d = sys.argv[1]
fig, (a, b, c, e) = plt.subplots(1, 4, figsize=(17, 4))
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
t = np.loadtxt(d + "/stripes.txt", skiprows=1, ndmin=2)  # dx a b stripes q err q_outer err outer_from
ref = t[0, 4]
c.errorbar(t[:, 0], (t[:, 4] - ref) / ref, yerr=t[:, 5] / abs(ref), fmt="o-", capsize=2,
           label="q over |x| in [%g, %g] (fixed)" % (t[0, 1], t[0, 2]))
c.errorbar(t[:, 0], (t[:, 6] - ref) / ref, yerr=t[:, 7] / abs(ref), fmt="s--", capsize=2,
           label="q_outer (|x| from %s)" % ", ".join("%g" % x for x in t[:, 8]))
c.axhline(0, color="0.6", lw=0.6)
c.set_xscale("log", base=2)
c.set_xlabel("stripe width dx (one trajectory)"), c.set_ylabel("relative to the fixed region at dx = %g" % t[0, 0])
c.set_title("stripe width: a fixed region against q_outer (8e6 coll.)", fontsize=9)
c.legend(fontsize=6)
v = np.loadtxt(d + "/verdicts.txt", skiprows=1, ndmin=2)  # alpha collisions cpu kres_exact kres_measured local
for alpha, col in zip(sorted(set(v[:, 0]), reverse=True), ("C0", "C3")):
    w = v[v[:, 0] == alpha]
    for y, mark, name in ((w[:, 3], "o-", "compare exact-flux"), (w[:, 4], "s--", "compare measured"),
                          (2.576 * w[:, 5], "^:", "local test")):
        ok = y > 0
        if ok.any():
            e.loglog(w[ok, 2], y[ok], mark, color=col, ms=3, label=f"alpha {alpha:g}: {name}")
            e.loglog(w[ok, 2], y[ok][-1] * np.sqrt(w[ok, 2][-1] / w[ok, 2]), "k:", lw=0.6)
e.axhline(0.01, color="0.5", lw=0.6)
e.set_xlabel("simulation CPU time [s]"), e.set_ylabel("kappa resolution (p = 0.01, power 1/2)")
e.set_title("what a verdict costs (dotted: 1/sqrt(t); grey: 1 %)", fontsize=9)
e.legend(fontsize=5.5), e.grid(alpha=0.3, which="both")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
