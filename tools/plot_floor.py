#!/usr/bin/python3
"""The wall pressure under a collapsing bubble (docs/validation.md "Bubble jet", the UNDEX floor
case): for each uwx run folder, the pressure history of its gauges (gauges.csv) with the
bubble's equivalent radius (bubble.csv) on a second axis and its volume minimum marked; one
panel per run. Prints each gauge's peak and its time, and the minimum's time.

usage: /usr/bin/python3 tools/plot_floor.py OUT.png LABEL=RUN [LABEL=RUN ...] [--t0 T]
       [--ylim LO,HI]
--t0: the first time drawn [s] (default: 0.6 of the volume minimum's time); --ylim: the pressure
axis [MPa].
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--t0", type=float, default=None)
    ap.add_argument("--ylim", default=None)
    a = ap.parse_args()
    fig, axes = plt.subplots(1, len(a.runs), figsize=(4.8 * len(a.runs), 3.6), dpi=90,
                             squeeze=False)
    for ax, spec in zip(axes[0], a.runs):
        label, run = spec.split("=", 1)
        g = np.genfromtxt(os.path.join(run, "gauges.csv"), delimiter=",", names=True)
        b = np.genfromtxt(os.path.join(run, "bubble.csv"), delimiter=",", names=True)
        k = int(np.argmin(b["volume"]))
        t_min = b["t"][k]
        t0 = a.t0 if a.t0 is not None else 0.6 * t_min
        print("%s: volume minimum at t = %.5f s (R_eq %.4f m of %.4f m)" %
              (label, t_min, b["radius_equiv"][k], b["radius_equiv"][0]))
        shown = g["t"] >= t0
        for name in g.dtype.names[1:]:
            p = g[name]
            i = int(np.argmax(np.where(shown, p, -np.inf)))
            print("  %-16s peak %.3f MPa at t = %.5f s (%+.2f ms from the minimum)" %
                  (name, p[i] / 1e6, g["t"][i], 1e3 * (g["t"][i] - t_min)))
            ax.plot(g["t"][shown] * 1e3, p[shown] / 1e6, lw=0.9, label=name)
        ax.axvline(t_min * 1e3, color="0.5", lw=0.6, ls="--")
        ax.set_xlabel("t [ms] of the bubble stage")
        ax.set_ylabel("wall pressure [MPa]")
        if a.ylim:
            ax.set_ylim(*(float(v) for v in a.ylim.split(",")))
        ax.set_title(label, fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
        rx = ax.twinx()
        keep = b["t"] >= t0
        rx.plot(b["t"][keep] * 1e3, b["radius_equiv"][keep], color="k", lw=1.0, ls=":")
        rx.set_ylabel("R_eq [m] (dotted)")
        rx.set_ylim(0, None)
    fig.tight_layout()
    fig.savefig(a.out)
    print(a.out)


if __name__ == "__main__":
    main()
