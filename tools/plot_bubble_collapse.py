#!/usr/bin/python3
"""SPH bubble radius R(t) against Rayleigh-Plesset (and Keller-Miksis) histories.

usage: /usr/bin/python3 tools/plot_bubble_collapse.py OUT.png LABEL=FILE.csv [LABEL=FILE.csv ...]
A FILE.csv is either a t,R table (bubble_collapse_test's UWX_BUBBLE_COLLAPSE_CSV, or uwx-rp
--csv's t,R,Rdot,P_gas: drawn in black) or a bubble.csv of uwx (R = (3 * 8 V / (4 pi))^(1/3),
the octant's volume V). Labels starting with "RP" or "KM" are drawn as black lines.
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def radius(path):
    d = np.genfromtxt(path, delimiter=",", names=True)
    if "R" in d.dtype.names:
        return d["t"], d["R"]
    return d["t"], np.cbrt(3 * 8 * d["volume"] / (4 * np.pi))


def main():
    out, runs = sys.argv[1], sys.argv[2:]
    fig, ax = plt.subplots(figsize=(5.6, 3.5), dpi=90)
    for spec in runs:
        label, path = spec.rsplit("=", 1)
        t, r = radius(path)
        ref = label.startswith(("RP", "KM"))
        style = dict(color="k", lw=1.6, ls="-" if label.startswith("RP") else "--") if ref else dict(lw=1.1)
        ax.plot(t * 1e3, r, label=label, **style)
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("R [m]")
    ax.set_xlim(0, 110)
    ax.set_ylim(0, 0.6)
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title("CASE 1 bubble from Rmax at rest (octant, c0 = 1500 m/s)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out)


if __name__ == "__main__":
    main()
