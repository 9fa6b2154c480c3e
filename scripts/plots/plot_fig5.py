#!/usr/bin/python3
"""Fig. 5 from the fits of a sweep over alpha: kappa and mu/eps against alpha (whole box, with the
inner/outer-half values as a band) and kappa0 of the closures. Sign: q = -kappa dT/dx - mu dn/dx (the
paper's mu is minus ours). usage: plot.py SWEEP_WORKDIR OUT.png"""
import glob
import json
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = []
for d in sorted(glob.glob(sys.argv[1] + "/point_*")):
    fit = json.load(open(d + "/fit.json"))
    text = h5py.File(d + "/run.h5", "r")["/scene"].attrs["text"]
    text = text.decode() if isinstance(text, bytes) else text
    alpha = [float(l.split("=")[1]) for l in text.splitlines() if l.startswith("# system.alpha")][0]
    rows.append((alpha, fit))
rows.sort()
a = [r[0] for r in rows]
fig, (k_ax, m_ax) = plt.subplots(1, 2, figsize=(9, 3.8))
for region, style in (("whole", "o-"), ("inner", "v:"), ("outer", "^:")):
    k = [r[1]["fits"][region]["kappa"] for r in rows]
    ke = [r[1]["fits"][region]["kappa_error_jackknife"] for r in rows]
    m = [r[1]["fits"][region]["mu_over_eps"] for r in rows]
    me = [r[1]["fits"][region]["mu_error_jackknife"] / (1 - x * x) for x, r in zip(a, rows)]
    k_ax.errorbar(a, k, yerr=ke, fmt=style, ms=4, capsize=2, label=f"fit, {region}")
    m_ax.errorbar(a, m, yerr=me, fmt=style, ms=4, capsize=2, label=f"fit, {region}")
for name in ("jenkins-richman", "garzo-dufty"):
    k_ax.plot(a, [r[1]["closures"][name]["kappa0"] for r in rows], "--", label=f"kappa0 {name}")
k_ax.set_xlabel("alpha"), k_ax.set_ylabel("kappa"), k_ax.legend(fontsize=7, frameon=False)
m_ax.set_xlabel("alpha"), m_ax.set_ylabel("mu / eps  (q = -kappa T' - mu n')"), m_ax.legend(fontsize=7, frameon=False)
fig.suptitle("Fig. 5: transport coefficients from the measured profiles", fontsize=9)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
