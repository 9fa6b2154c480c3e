#!/usr/bin/python3
"""Fig. 4 from a sweep over Lx: Lx q_x against x/Lx, measured (points) and theory (lines); with POINTDIR
(a point with run.h5 and fit.h5) an inset of q = -kappa T' - mu n' from the measured T(x), n(x) with the
jenkins-richman kappa_loc(x), mu_loc(x) and with the constant kappa0, mu0, against the measured q_x.
usage: plot.py SWEEP.h5 OUT.png [POINTDIR]"""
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
ax.legend(fontsize=7, frameon=False, loc="lower left")
if len(sys.argv) > 3:
    import numpy as np

    run = h5py.File(sys.argv[3] + "/run.h5", "r")["/observables"]
    fit = h5py.File(sys.argv[3] + "/fit.h5", "r")["/fit/closures/jenkins-richman"]
    x, T, n = run["stripes/centres"][()], run["T/value"][()], run["n/value"][()]
    q, qe = run["q_x/value"][()], run["q_x/error"][()]
    dx = x[1] - x[0]
    dT, dn = np.gradient(T, dx), np.gradient(n, dx)
    inner = slice(2, len(x) - 2)  # stripes whose neighbours the centres fully reach
    q_loc = -fit["kappa_loc"][()] * dT - fit["mu_loc"][()] * dn
    q_0 = -fit.attrs["kappa0"] * dT - fit.attrs["mu0"] * dn
    ins = ax.inset_axes([0.62, 0.6, 0.36, 0.36])
    ins.errorbar(x[inner], q[inner], yerr=qe[inner], fmt="k.", ms=3, label="measured")
    ins.plot(x[inner], q_loc[inner], "-", lw=1, label="kappa_loc, mu_loc")
    ins.plot(x[inner], q_0[inner], "--", lw=1, label="kappa0, mu0")
    ins.tick_params(labelsize=6)
    ins.set_title(f"q_x, Lx = {x[-1] - x[0] + dx:g}", fontsize=7)
    ins.legend(fontsize=5, frameon=False)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
