#!/usr/bin/python3
"""A bubble's collapse near a wall (docs/validation.md "Bubble jet"): for each uwx run folder,
the equivalent radius R/Rmax (bubble.csv) against t/T_R, and, for the runs with jet.csv, the
poles on the axis (the bubble's extent along it) and the centroid over the stand-off, with the
volume minimum marked; T_R = 0.915 Rmax sqrt(rho/(P_ref - P(Rmax))) of the bubble_collapse_rp
state unless --rmax/--pmax/--pref say otherwise.

usage: /usr/bin/python3 tools/plot_jet.py OUT.png LABEL=RUN[@Y] [LABEL=RUN[@Y] ...]
           [--rmax 0.564057] [--pmax 5946.2] [--pref 135660]
A RUN that is a .csv file is a t,R history of uwx-rp --csv (e.g. Keller-Miksis in open water),
drawn in black. @Y: the boundary (wall or free surface) is the plane y = Y (default 0): the
positions on the axis are drawn as their distance from it over the initial stand-off.
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--rmax", type=float, default=0.564057)
    ap.add_argument("--pmax", type=float, default=5946.2)
    ap.add_argument("--pref", type=float, default=135660.0)
    a = ap.parse_args()
    t_r = 0.915 * a.rmax * math.sqrt(1000.0 / (a.pref - a.pmax))
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(9.5, 3.6), dpi=90)
    for spec in a.runs:
        label, run = spec.split("=", 1)
        run, _, at = run.partition("@")
        y_b = float(at) if at else 0.0
        if run.endswith(".csv"):
            h = np.genfromtxt(run, delimiter=",", names=True)
            ax.plot(h["t"] / t_r, h["R"] / h["R"][0], color="k", lw=1.4, ls="--", label=label)
            continue
        b = np.genfromtxt(os.path.join(run, "bubble.csv"), delimiter=",", names=True)
        k = int(np.argmin(b["volume"]))
        line, = ax.plot(b["t"] / t_r, b["radius_equiv"] / b["radius_equiv"][0], lw=1.1,
                        label=label)
        ax.plot(b["t"][k] / t_r, b["radius_equiv"][k] / b["radius_equiv"][0], "o",
                color=line.get_color(), ms=3)
        jet = os.path.join(run, "jet.csv")
        if not os.path.exists(jet):
            continue
        j = np.genfromtxt(jet, delimiter=",", names=True)
        d = abs(j["centroid"][0] - y_b)
        for col, ls in (("pole_lo", "-"), ("pole_hi", "-"), ("centroid", ":")):
            bx.plot(j["t"] / t_r, abs(j[col] - y_b) / d, ls=ls, color=line.get_color(), lw=1.0,
                    label=label if col == "pole_lo" else None)
    ax.set_xlabel("t / T_R")
    ax.set_ylabel("R / Rmax")
    ax.set_ylim(0, 1.05)
    ax.set_xlim(0, 1.6)
    ax.axvline(1.0, color="0.6", lw=0.6)
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title("equivalent radius (dots: the volume minimum)", fontsize=9)
    bx.set_xlabel("t / T_R")
    bx.set_ylabel("distance from the boundary / stand-off d")
    bx.legend(fontsize=7, loc="lower left")
    bx.set_title("poles (solid) and centroid (dotted); the boundary at 0", fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out)
    print(a.out)


if __name__ == "__main__":
    main()
