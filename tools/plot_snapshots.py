#!/usr/bin/python3
"""Particle snapshots of a 2D uwx run, read through its XDMF index as ParaView reads it.

usage: /usr/bin/python3 tools/plot_snapshots.py RUN.xmf OUT.png FIELD T1 [T2 ...]
Draws the particles nearest in time to each T, coloured by FIELD (e.g. pressure).
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from xdmf_series import read, series  # noqa: E402  (tools/xdmf_series.py)


def main():
    xmf, out, field = sys.argv[1], sys.argv[2], sys.argv[3]
    times = [float(t) for t in sys.argv[4:]]
    steps = series(xmf)
    ncol = 2
    nrow = (len(times) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(6 * ncol, 2.6 * nrow), squeeze=False)
    snaps = []
    for t in times:
        tt, items = min(steps, key=lambda s: abs(s[0] - t))
        snaps.append((tt, read(items["position"]), read(items[field])))
    allx = np.concatenate([s[1] for s in snaps])
    lo, hi = np.percentile(snaps[0][2], 1), np.percentile(snaps[0][2], 99)  # first snapshot's range
    for ax, (tt, x, f) in zip(axes.flat, snaps):
        sc = ax.scatter(x[:, 0], x[:, 1], c=f, s=0.3, cmap="viridis", vmin=lo, vmax=hi)
        ax.set_aspect("equal")
        ax.set_xlim(allx[:, 0].min(), allx[:, 0].max())
        ax.set_ylim(allx[:, 1].min(), allx[:, 1].max())
        ax.set_title(f"t = {tt:.3f} s")
        fig.colorbar(sc, ax=ax, shrink=0.7, label=field)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
