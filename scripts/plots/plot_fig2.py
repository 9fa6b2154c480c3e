#!/usr/bin/python3
"""Paper Fig. 2 from a measured run: q_x, q_kin and q_int against x/L_x with error bars, zeta in an inset.

usage: plot_fig2.py RUN.h5 [OUT.png]     (RUN.h5 from `granflux simulate` with q_kin, q_int and zeta observed)
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else path.rsplit(".", 1)[0] + "_fig2.png"
    with h5py.File(path, "r") as f:
        if "/observables" not in f:
            sys.exit(f"{path}: no /observables group (run `granflux simulate` with a [measure] table)")
        o = f["/observables"]
        missing = [k for k in ("q_kin", "q_int", "q_x", "zeta") if k not in o]
        if missing:
            sys.exit(f"{path}: observables {', '.join(missing)} were not measured (list q_kin, q_int, zeta)")
        x = o["stripes/centres"][()]
        Lx = o["stripes/edges"][-1] - o["stripes/edges"][0]
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for key, label, style in (("q_x", r"$q_x$", "o-"), ("q_kin", r"$q^{\rm kin}_x$", "s--"),
                                  ("q_int", r"$q^{\rm int}_x$", "^:")):
            ax.errorbar(x / Lx, o[key]["value"][()], yerr=o[key]["error"][()], fmt=style, ms=4, capsize=2,
                        label=label)
        ax.axhline(0, color="0.6", lw=0.6)
        ax.set_xlabel(r"$x / L_x$")
        ax.set_ylabel(r"heat flux $q$  [$m v_0^3 / a$]")
        ax.legend(loc="lower left", frameon=False)
        inset = ax.inset_axes([0.62, 0.62, 0.35, 0.33])
        inset.errorbar(x / Lx, o["zeta"]["value"][()], yerr=o["zeta"]["error"][()], fmt="k.-", ms=3, capsize=1)
        inset.set_title(r"$\zeta$", fontsize=9)
        inset.tick_params(labelsize=7)
        blocks = o.attrs["blocks"]
        ax.set_title(f"{path.split('/')[-1]}: {blocks} blocks, warm-up {o.attrs['warmup_duration']:.4g}", fontsize=9)
        fig.tight_layout()
        fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
