#!/usr/bin/python3
"""A tank at rest, uniform and with a refined band (inputs/hydrostatic_2d.yaml,
inputs/hydrostatic_refined_2d.yaml): |v|max / sqrt(gH) and the rms pressure error against
rho g (H - y) over time, and the pressure error against y at the last output, per level.

usage: /usr/bin/python3 tools/plot_refined_tank.py OUT.png UNIFORM_RUN REFINED_RUN
Prints the table of docs/validation.md "Refined tank".
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xdmf_series import index_of, read, series  # noqa: E402

RHO, G, H = 1000.0, 9.81, 1.0


def history(run):
    """[(t, |v|max/sqrt(gH), rms error)], and the last output's y, error and level."""
    rows, last = [], None
    for t, f in series(index_of(run)):
        x, v, p = read(f["position"]), read(f["velocity"]), read(f["pressure"])
        err = (p - RHO * G * (H - x[:, 1])) / (RHO * G * H)
        vmax = np.linalg.norm(v, axis=1).max() / np.sqrt(G * H)
        rows.append((t, vmax, np.sqrt(np.mean(err**2))))
        level = read(f["level"]) if "level" in f else np.zeros(len(p))
        last = (x[:, 1], err, level)
    return np.array(rows), last


def main():
    out, uniform, refined = sys.argv[1:4]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    for label, run in (("uniform dx = 0.025 m", uniform), ("refined band (levels 0-2)", refined)):
        h, (y, err, level) = history(run)
        ax[0].semilogy(h[1:, 0], h[1:, 1], "-o", ms=3, label=label)
        ax[1].plot(h[:, 0], 100 * h[:, 2], "-o", ms=3, label=label)
        late = h[:, 0] >= 0.3
        print(f"{label}: |v|max/sqrt(gH) at t = {h[-1, 0]:.3f} s {h[-1, 1]:.3g} (max over "
              f"t >= 0.3 s {h[late, 1].max():.3g}); rms {100 * h[-1, 2]:.2f} % (max over "
              f"t >= 0.3 s {100 * h[late, 2].max():.2f} %)")
        if "refined" in label:
            for lv in np.unique(level):
                m = level == lv
                ax[2].plot(100 * err[m], y[m], ".", ms=2, label=f"level {int(lv)}")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("|v|max / sqrt(gH)")
    ax[0].legend()
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("pressure error rms [% of rho g H]")
    ax[1].axhline(1.5, color="k", ls=":", label="1.5 %")
    ax[1].legend()
    ax[2].set_xlabel("p - rho g (H - y) [% of rho g H], refined, last output")
    ax[2].set_ylabel("y [m]")
    ax[2].axhspan(0.45, 0.55, color="0.9")
    ax[2].legend(markerscale=5)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
