#!/usr/bin/python3
"""Plot T(x), n(x), q(x) of a granflux continuum result file: plot_profile.py RESULT.h5 OUT.png"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_profile.py RESULT.h5 OUT.png")
    with h5py.File(sys.argv[1], "r") as f:
        g = f["/continuum"]
        if int(g.attrs["converged"]) != 1:
            sys.exit("plot_profile: the solve did not converge: " + text(g.attrs["error"]))
        p = g["profiles"]
        x, T, n, q = (p[k][()] for k in ("x", "T", "n", "q"))
        title = f"{text(g.attrs['closure'])} ({text(g.attrs['method'])}), P = {g.attrs['pressure']:.6g}"
    fig, ax = plt.subplots(3, 1, figsize=(6, 8), sharex=True)
    for a, y, lab in zip(ax, (T, n, q), ("T", "n", "q_x")):
        a.plot(x, y, "-")
        a.set_ylabel(lab)
        a.grid(alpha=0.3)
    ax[2].axhline(0, color="k", lw=0.5)
    ax[2].set_xlabel("x")
    ax[0].set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=100)


if __name__ == "__main__":
    main()
