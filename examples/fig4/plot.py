#!/usr/bin/python3
"""Fig. 4 from a sweep over Lx: Lx q_x against x/Lx, measured (points) and theory (lines).
usage: plot.py SWEEP.h5 OUT.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

f = h5py.File(sys.argv[1], "r")
lengths = f["/summary/system.Lx"][()]
fig, ax = plt.subplots(figsize=(6.4, 4.4))
for i, L in enumerate(lengths):
    g = f[f"/points/point_{i:05d}"]
    c = f"C{i % 10}"
    phi0 = 256 * 3.141592653589793 / (4 * L * 25.0)
    if "observables" in g and "q_x" in g["observables"]:
        o = g["observables"]
        x = o["stripes/centres"][()]
        ax.errorbar(x / L, L * o["q_x/value"][()], yerr=L * o["q_x/error"][()], fmt="o", ms=3, color=c, capsize=1.5,
                    label=f"Lx = {L:g} (phi0 = {phi0:.3g})")
    if "continuum" in g and "profiles" in g["continuum"]:
        p = g["continuum/profiles"]
        ax.plot(p["x"][()] / L, L * p["q"][()], "-", color=c, lw=1)
ax.axhline(0, color="0.6", lw=0.6)
ax.set_xlabel("x / Lx")
ax.set_ylabel(r"$L_x q_x$")
ax.set_title("Fig. 4 (alpha = 0.99, N/Ly = 10.24): measured (points), jenkins-richman (lines)", fontsize=9)
ax.legend(fontsize=7, frameon=False)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
