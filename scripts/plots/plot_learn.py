#!/usr/bin/python3
"""A learnt closure from `granflux learn`: p*, zeta*, kappa*, mu* against phi at each alpha learnt
from, with the band of one standard error from the fit's covariance, beside the published closures.

usage: plot_learn.py LEARNT.h5 [OUT.png]
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"pstar": "p*", "zeta": "ζ*", "kappa": "κ* = κ/κ0", "mu": "μ* = μ n/(T κ0)"}
STYLES = {"jenkins-richman": ":", "garzo-dufty": "--", "elastic-enskog": "-."}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else path.rsplit(".", 1)[0] + ".png"
    with h5py.File(path, "r") as f:
        if "/learnt/curves" not in f:
            sys.exit(f"{path}: no /learnt/curves (made by `granflux learn`)")
        curves = [f["/learnt/curves"][k] for k in sorted(f["/learnt/curves"].keys())]
        fig, axes = plt.subplots(1, 4, figsize=(15, 3.8))
        colours = plt.cm.viridis([i / max(len(curves) - 1, 1) for i in range(len(curves))])
        for c, colour in zip(curves, colours):
            alpha = c.attrs["alpha"]
            phi = c["phi"][()]
            for ax, q in zip(axes, LABELS):
                v, e = c[q]["learnt"][()], c[q]["learnt_error"][()]
                ax.plot(phi, v, "-", color=colour, lw=1.6, label=f"learnt, α = {alpha:g}")
                ax.fill_between(phi, v - e, v + e, color=colour, alpha=0.3, lw=0)
                for name, style in STYLES.items():
                    if name in c[q]:
                        ax.plot(phi, c[q][name][()], style, color=colour, lw=0.9)
        for ax, q in zip(axes, LABELS):
            ax.set_xlabel("φ")
            ax.set_title(LABELS[q], fontsize=10)
        handles = [plt.Line2D([], [], color="k", ls=s, lw=0.9, label=n) for n, s in STYLES.items()]
        axes[0].legend(fontsize=7, loc="upper left")
        axes[3].legend(handles=handles, fontsize=7, loc="best")
        base = f["/learnt"].attrs["base"]
        base = base.decode() if isinstance(base, bytes) else base
        fig.suptitle(f"closure learnt as corrections to {base} (band: one standard error)",
                     fontsize=10)
        fig.tight_layout()
        fig.savefig(out, dpi=120)
    print(f"plot_learn.py: wrote {out}")


if __name__ == "__main__":
    main()
