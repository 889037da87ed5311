#!/usr/bin/python3
"""Bubble radius against time since the detonation for explosion runs (bubble.csv and
transition.json of `uwx inputs/tnt55g.yaml` runs), with Willis's empirical first period and
Keller-Miksis's (docs/validation.md "Bubble pulsation").

usage: /usr/bin/python3 tools/plot_pulsation.py OUT.png RUN[=LABEL] [RUN[=LABEL] ...]
           [--uwx-rp build/app/uwx-rp]
With --uwx-rp, Keller-Miksis's R(t) from the last run's bubble-stage start (Rmax at rest at
P(Rmax), its depth) is drawn too: the model the bubble stage is checked against.
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from pulsation_table import keller_miksis_command


def keller_miksis_history(uwx_rp, j):
    """t, R of Keller-Miksis from Rmax at rest at P(Rmax) (uwx-rp --csv)."""
    with tempfile.TemporaryDirectory() as tmp:
        csv = os.path.join(tmp, "km.csv")
        subprocess.run(keller_miksis_command(uwx_rp, j) + ["--csv", csv], check=True,
                       capture_output=True)
        h = np.genfromtxt(csv, delimiter=",", names=True)
    return h["t"], h["R"]


def main(out, runs, uwx_rp=None):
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
    if uwx_rp:
        t_km, r_km = keller_miksis_history(uwx_rp, j)
        t_km = t_km + j["t_star"] + j["half_period_KM"]
        ax.plot(t_km, r_km, color="0.3", lw=1.0, ls="--",
                label="Keller-Miksis from the bubble stage's start")
        # The first period as tools/pulsation_table.py counts it: detonation to the model's minimum.
        t_first = t_km[np.argmin(r_km[: np.argmax(np.diff(r_km) > 0) + 2])]
        ax.axvline(t_first, color="0.5", ls=":", lw=1.0,
                   label=f"Keller-Miksis's first period {t_first:.4f} s")
    else:
        ax.axvline(2 * j["half_period_KM"], color="0.5", ls=":", lw=1.0,
                   label=f"2 x Keller-Miksis's time to Rmax {2 * j['half_period_KM']:.4f} s")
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
    args = sys.argv[1:]
    rp = None
    if "--uwx-rp" in args:
        k = args.index("--uwx-rp")
        rp = args[k + 1]
        del args[k:k + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    main(args[0], args[1:], rp)
