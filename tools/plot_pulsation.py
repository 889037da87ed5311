#!/usr/bin/python3
"""Bubble radius against time since the detonation for explosion runs (bubble.csv and
transition.json of `uwx inputs/tnt55g.yaml` runs), with Willis's empirical first period and
Keller-Miksis's (docs/validation.md "Bubble pulsation").

usage: /usr/bin/python3 tools/plot_pulsation.py OUT.png RUN[=LABEL] [RUN[=LABEL] ...]
"""
import json
import os
import sys

import numpy as np


def main(out, runs):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.0, 4.2))
    j = None
    for spec in runs:
        run, _, label = spec.partition("=")
        d = np.genfromtxt(os.path.join(run, "bubble.csv"), delimiter=",", names=True)
        with open(os.path.join(run, "transition.json")) as f:
            j = json.load(f)
        t0 = j["t_star"] + j["half_period_KM"]  # the bubble stage starts at Rmax
        ax.plot(d["t"] + t0, d["radius_equiv"], label=label or os.path.basename(run.rstrip("/")))
    t_emp = 2 * j["half_period_empirical"]
    ax.axvline(t_emp, color="k", ls="--", lw=0.8, label=f"empirical first period {t_emp:.4f} s")
    ax.axvline(2 * j["half_period_KM"], color="0.5", ls=":", lw=1.0,
               label=f"Keller-Miksis, open water {2 * j['half_period_KM']:.4f} s")
    ax.axhline(j["Rmax_empirical"], color="k", ls="-.", lw=0.6,
               label=f"empirical Rmax {j['Rmax_empirical']:.3f} m")
    ax.set_xlabel("time since the detonation [s]")
    ax.set_ylabel("equivalent radius [m]")  # 3D (3V/4π)^(1/3), 2D (A/π)^(1/2)
    ax.set_xlim(0, None)
    ax.set_ylim(0, None)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
