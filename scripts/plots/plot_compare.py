#!/usr/bin/python3
"""Theory against measurement from `granflux compare` output: T, n, q_x (and zeta, p_xx when measured)
with error bars and the theory stripe averages, and below each the residuals in error bars.

usage: plot_compare.py COMPARE.h5 [OUT.png]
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
    out = sys.argv[2] if len(sys.argv) > 2 else path.rsplit(".", 1)[0] + ".png"
    with h5py.File(path, "r") as f:
        if "/compare" not in f:
            sys.exit(f"{path}: no /compare group (made by `granflux compare`)")
        closures = list(f["/compare"].keys())
        first = f["/compare"][closures[0]]
        fields = [k for k in ("T", "n", "q_x", "zeta", "p_xx") if k in first]
        fig, axes = plt.subplots(2, len(fields), figsize=(3.6 * len(fields), 5.2), sharex=True,
                                 gridspec_kw={"height_ratios": [3, 1.3]}, squeeze=False)
        x = first["x"][()]
        for i, name in enumerate(fields):
            top, bottom = axes[0][i], axes[1][i]
            m = first[name]
            top.errorbar(x, m["measured"][()], yerr=m["error"][()], fmt="k.", ms=4, capsize=1.5, label="measured")
            for c in closures:
                g = f["/compare"][c][name]
                top.plot(x, g["theory"][()], "-", lw=1.2, label=c)
                bottom.plot(x, g["z"][()], "o-", ms=2.5, lw=0.8, label=c)
            top.set_title(name, fontsize=10)
            bottom.axhline(0, color="0.5", lw=0.6)
            bottom.axhspan(-2, 2, color="0.9")
            bottom.set_xlabel("x")
            if i == 0:
                bottom.set_ylabel("(meas - theory)/err")
                top.legend(fontsize=7, frameon=False)
        fig.suptitle(f"{f['/compare'].attrs['run'].decode() if isinstance(f['/compare'].attrs['run'], bytes) else f['/compare'].attrs['run']}", fontsize=9)
        fig.tight_layout()
        fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
