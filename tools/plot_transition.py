#!/usr/bin/python3
"""The products' mean pressure against the bubble radius (transition.csv of uwx runs) with the
K1 gas law p = K1 (W/V)^1.25 (thesis eq. 2.1) and the thesis's transition state for CASE 1
(docs/validation.md "Transition point, CASE 1").

usage: /usr/bin/python3 tools/plot_transition.py OUT.png RUN [RUN ...]
"""
import os
import sys

import numpy as np


def main(out, runs):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    w = None
    for run in runs:
        d = np.genfromtxt(os.path.join(run, "transition.csv"), delimiter=",", names=True)
        ok = np.isfinite(d["k1_pressure"])
        # W from the law itself: p_law = K1 (W/V)^1.25.
        w = d["volume"][ok][0] * (d["k1_pressure"][ok][0] / 1.396e5) ** (1 / 1.25)
        ax.loglog(d["radius"][ok] * 100, d["mean_pressure"][ok] / 1e6, label=f"SPH {os.path.basename(run.rstrip('/'))}")
    r = np.linspace(2.2, 20, 200) / 100
    v = 4 / 3 * np.pi * r**3
    ax.loglog(r * 100, 1.396e5 * (w / v) ** 1.25 / 1e6, "k--", label=f"K1 law, W = {w * 1e3:.1f} g")
    ax.loglog([4.465], [80.33], "ro", label="thesis transition (3D, 30³): 0.83 ms")
    ax.set_xlabel("bubble radius R = (3V/4π)^(1/3) [cm]")
    ax.set_ylabel("mean products pressure [MPa]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
