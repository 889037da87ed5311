#!/usr/bin/python3
"""The confinement of the explosion bubble by its tank (docs/validation.md "Confinement"): the
bubble radius against time since the detonation for tanks of several widths, and the first
period against the tank's width, with Willis's open-water period, Keller-Miksis's (the sizing's
model in an unbounded liquid) and the open-water SPH runs.

usage: /usr/bin/python3 tools/plot_confinement.py OUT.png WIDTH=RUN [WIDTH=RUN ...]
           [--open RUN[=LABEL] ...] [--uwx-rp build/app/uwx-rp]
WIDTH is the full tank's width [m]; RUN a folder with bubble.csv and transition.json.
"""
import argparse
import json
import os

import numpy as np

from pulsation_table import extrema, keller_miksis


def load(run):
    d = np.genfromtxt(os.path.join(run, "bubble.csv"), delimiter=",", names=True)
    with open(os.path.join(run, "transition.json")) as f:
        j = json.load(f)
    t0 = j["t_star"] + j["half_period_KM"]  # the bubble stage starts at Rmax
    r = d["radius_equiv"]
    t_min = extrema(d["t"], r / r[0])["t_min"]
    return d["t"] + t0, r, t0 + t_min, j


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("tanks", nargs="+", metavar="WIDTH=RUN")
    ap.add_argument("--open", action="append", default=[], metavar="RUN[=LABEL]")
    ap.add_argument("--uwx-rp", default="build/app/uwx-rp")
    a = ap.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11.0, 4.2))
    widths, periods, j = [], [], None
    for spec in a.tanks:
        w, _, run = spec.partition("=")
        t, r, period, j = load(run)
        widths.append(float(w))
        periods.append(period)
        ax.plot(t, r, label="tank %s m wide: first period %.4f s" % (w, period))
    for spec, style in zip(a.open, ["--", (0, (6, 2, 1, 2)), (0, (1, 1))]):
        run, _, label = spec.partition("=")
        t, r, period, j = load(run)
        ax.plot(t, r, color="k", ls=style, lw=0.9, label="%s: %.4f s" % (label or run, period))
        bx.axhline(period, color="k", ls=style, lw=0.9, label=label or run)
    willis = 2 * j["half_period_empirical"]
    ax.axvline(willis, color="k", ls=":", lw=0.8, label="Willis, open water %.4f s" % willis)
    ax.set_xlabel("time since the detonation [s]")
    ax.set_ylabel("equivalent radius (3V/4π)^(1/3) [m]")
    ax.set_xlim(0, None)
    ax.set_ylim(0, None)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    order = np.argsort(widths)
    bx.plot(np.array(widths)[order], np.array(periods)[order], "o-", label="SPH, tank (dx = 0.1 m)")
    bx.axhline(willis, color="k", ls=":", lw=0.8, label="Willis 2.11 W^(1/3)/(D+10)^(5/6)")
    # Detonation to the model's minimum, as tools/pulsation_table.py counts the first period.
    km = j["t_star"] + j["half_period_KM"] + keller_miksis(a.uwx_rp, j)["t_min"]
    bx.axhline(km, color="0.5", ls="-.", lw=0.9, label="Keller-Miksis, unbounded water")
    bx.set_xlabel("tank width [m] (depth 7 m, charge at 3.5 m)")
    bx.set_ylabel("first bubble period [s]")
    bx.set_xticks(sorted(widths))
    bx.set_xlim(0, 1.08 * max(widths))
    bx.grid(alpha=0.3)
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
