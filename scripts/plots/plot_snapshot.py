#!/usr/bin/python3
"""The disks of an H5MD snapshot (a run file of `granflux simulate` with simulation.snapshot_every > 0),
drawn to scale in their box, coloured by kinetic energy or by local density; sawtooth walls carry
arrows in the direction they drive. Used by `granflux snapshot`.

usage: plot_snapshot.py FILE --frame K --png OUT.png [--color energy|density] [--walls LEFT,RIGHT] [--profile]
       plot_snapshot.py FILE --movie OUT.gif|OUT.mp4 [--color ...] [--walls ...]
"""
import argparse
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import animation  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402


def local_density(xy, Ly, radius=2.0):
    """Disks per unit area within `radius` of each disk (itself included), periodic in y."""
    d = xy[:, None, :] - xy[None, :, :]
    d[..., 1] -= Ly * np.round(d[..., 1] / Ly)
    count = (np.einsum("ijk,ijk->ij", d, d) < radius * radius).sum(axis=1)
    return count / (np.pi * radius * radius)


def colours(kind, xy, v, Ly):
    if kind == "density":
        return local_density(xy, Ly), "local density n (disks per a², within 2 a)"
    return 0.5 * np.einsum("ij,ij->i", v, v), "kinetic energy m v²/2"


def draw_walls(ax, walls, Lx, Ly):
    for side, kind in zip((-1, 1), walls):
        x = side * Lx / 2
        ax.axvline(x, color="black", lw=2.5 if kind != "periodic" else 0.8, ls="-" if kind != "periodic" else ":")
        if kind == "sawtooth":  # the wall moves into the gas at every hit: arrows pointing inward
            for y in np.linspace(0.1 * Ly, 0.9 * Ly, 5):
                ax.annotate("", xy=(x - side * 1.2, y), xytext=(x + side * 0.2, y),
                            arrowprops=dict(arrowstyle="->", color="tab:red", lw=1.5))


def main():
    p = argparse.ArgumentParser(usage=__doc__)
    p.add_argument("file")
    p.add_argument("--frame", type=int, default=0)
    p.add_argument("--png")
    p.add_argument("--movie")
    p.add_argument("--color", choices=("energy", "density"), default="energy")
    p.add_argument("--walls", default="sawtooth,sawtooth")
    p.add_argument("--profile", action="store_true", help="the measured n(x) of the run in a panel below")
    a = p.parse_args()
    f = h5py.File(a.file, "r")
    pos, vel = f["/particles/all/position"], f["/particles/all/velocity"]
    Lx, Ly = f["/particles/all/box/edges"][()]
    times = pos["time"][()]
    walls = a.walls.split(",")
    profile = a.profile and "/observables/n/value" in f
    size = (max(4.0, 8.0 * Lx / max(Lx, Ly)), max(4.0, 8.0 * Ly / max(Lx, Ly)) + 0.8)
    if profile:
        width = 7.0
        top = (width - 1.8) * Ly / (Lx + 3.0)
        fig, (ax, low) = plt.subplots(2, 1, figsize=(width, top + 2.6), sharex=True, layout="constrained",
                                      gridspec_kw={"height_ratios": [top, 2.0]})
        n = f["/observables/n"]
        low.errorbar(f["/observables/stripes/centres"][()], n["value"][()], yerr=n["error"][()], fmt="o-", ms=3)
        low.set_ylabel("n(x) / a⁻², run mean")
        low.set_xlabel("x / a")
    else:
        fig, ax = plt.subplots(figsize=size)
    ax.set_xlim(-Lx / 2 - 1.5, Lx / 2 + 1.5)
    ax.set_ylim(0, Ly)
    ax.set_aspect("equal")
    if not profile:
        ax.set_xlabel("x / a")
    ax.set_ylabel("y / a")
    draw_walls(ax, walls, Lx, Ly)
    xy, v = pos["value"][a.frame], vel["value"][a.frame]
    c, label = colours(a.color, xy, v, Ly)
    disks = EllipseCollection(np.ones(len(xy)), np.ones(len(xy)), np.zeros(len(xy)), units="xy", offsets=xy,
                              offset_transform=ax.transData, cmap="viridis", edgecolors="none")
    disks.set_array(c)
    ax.add_collection(disks)
    fig.colorbar(disks, ax=ax, label=label, shrink=0.8 if not profile else 1.0)
    title = ax.set_title(f"t = {times[a.frame]:.6g}, {len(xy)} disks")
    if a.png:
        fig.savefig(a.png, dpi=120, bbox_inches="tight")
        return 0
    if not a.movie:
        sys.exit("plot_snapshot.py: give --png or --movie")
    everything = [colours(a.color, pos["value"][k], vel["value"][k], Ly)[0] for k in range(len(times))]
    disks.set_clim(min(map(np.min, everything)), max(map(np.max, everything)))

    def frame(k):
        disks.set_offsets(pos["value"][k])
        disks.set_array(everything[k])
        title.set_text(f"t = {times[k]:.6g}, {pos['value'].shape[1]} disks")
        return disks, title

    anim = animation.FuncAnimation(fig, frame, frames=len(times), blit=False)
    if a.movie.endswith(".mp4"):
        if not animation.writers.is_available("ffmpeg"):
            sys.exit("plot_snapshot.py: an .mp4 needs ffmpeg (apt-get install ffmpeg); write a .gif instead")
        anim.save(a.movie, writer=animation.FFMpegWriter(fps=10), dpi=100)
    else:
        anim.save(a.movie, writer=animation.PillowWriter(fps=10), dpi=80)
    return 0


if __name__ == "__main__":
    sys.exit(main())
