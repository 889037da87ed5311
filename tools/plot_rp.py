#!/usr/bin/python3
"""Bubble radius R(t) from uwx-rp --csv histories, with the empirical Rmax and half period.

usage: /usr/bin/python3 tools/plot_rp.py OUT.png LABEL=HISTORY.csv [LABEL=HISTORY.csv ...]
           [--rmax M] [--half-period S] [--thesis T,R]
Each HISTORY.csv is the t,R,Rdot,P_gas table that `uwx-rp ... --csv FILE` writes. --rmax and
--half-period (from `uwx-rp --charge W --depth D`) are drawn as a dashed horizontal and vertical
line; --thesis marks a reference point (t, Rmax), e.g. the thesis's Rayleigh-Plesset result.
Prints each history's Rmax and time of Rmax.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+", metavar="LABEL=HISTORY.csv")
    ap.add_argument("--rmax", type=float, help="empirical Rmax [m]")
    ap.add_argument("--half-period", type=float, help="empirical half period [s]")
    ap.add_argument("--thesis", help="reference point t,R (s, m)")
    a = ap.parse_args()

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for spec in a.runs:
        label, path = spec.rsplit("=", 1)
        h = np.genfromtxt(path, delimiter=",", names=True)
        k = int(np.argmax(h["R"]))
        print(f"{label}: {len(h)} rows, Rmax {h['R'][k]:.6g} m at t = {h['t'][k]:.6g} s, "
              f"end t = {h['t'][-1]:.6g} s")
        ax.plot(h["t"] * 1e3, h["R"], label=label)
    if a.rmax:
        ax.axhline(a.rmax, color="k", ls="--", lw=0.8, label=f"empirical Rmax {a.rmax:.4g} m")
    if a.half_period:
        ax.axvline(a.half_period * 1e3, color="k", ls=":", lw=0.8,
                   label=f"empirical T/2 {a.half_period:.4g} s")
    if a.thesis:
        t, r = (float(v) for v in a.thesis.split(","))
        ax.plot([t * 1e3], [r], "rx", ms=8, label=f"thesis RP ({t:.5g} s, {r:.4g} m)")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("R [m]")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(loc="lower center", fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
