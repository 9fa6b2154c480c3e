#!/usr/bin/python3
"""Fig. 3 from a sweep over alpha: q_x / [eps (1+alpha)^2] against x/Lx, measured (points with error
bars) and continuum theory (lines, same colour). usage: plot.py SWEEP.h5 OUT.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

f = h5py.File(sys.argv[1], "r")
alphas = f["/summary/system.alpha"][()]
fig, ax = plt.subplots(figsize=(6.4, 4.4))
for i, a in enumerate(alphas):
    g = f[f"/points/point_{i:05d}"]
    scale = (1 - a * a) * (1 + a) ** 2
    c = f"C{i % 10}"
    if "observables" in g and "q_x" in g["observables"]:
        o = g["observables"]
        x = o["stripes/centres"][()]
        Lx = o["stripes/edges"][-1] - o["stripes/edges"][0]
        ax.errorbar(x / Lx, o["q_x/value"][()] / scale, yerr=o["q_x/error"][()] / scale, fmt="o", ms=3, color=c,
                    capsize=1.5, label=f"alpha = {a:g}")
    if "continuum" in g and "profiles" in g["continuum"]:
        p = g["continuum/profiles"]
        xs = p["x"][()]
        L = xs[-1] - xs[0] + 1.0
        ax.plot(xs / L, p["q"][()] / scale, "-", color=c, lw=1)
ax.axhline(0, color="0.6", lw=0.6)
ax.set_xlabel("x / Lx")
ax.set_ylabel(r"$q_x / [\varepsilon (1+\alpha)^2]$")
ax.set_title("Fig. 3: measured (points) and jenkins-richman theory (lines)", fontsize=9)
ax.legend(fontsize=7, frameon=False)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
