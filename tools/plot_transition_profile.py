#!/usr/bin/env python3
"""Plot the shock stage's state at the transition t* (transition_profile.csv of an explosion run):
pressure, density and radial velocity against the radius, the products shaded.

Usage: /usr/bin/python3 tools/plot_transition_profile.py OUT/transition_profile.csv [--out PNG]
       [--r-max R]   (R in m; default: the whole profile)
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("profile")
    ap.add_argument("--out", default="transition_profile.png")
    ap.add_argument("--r-max", type=float, default=None)
    a = ap.parse_args()
    d = np.genfromtxt(a.profile, delimiter=",", names=True)
    r, gas = d["r"], d["phase"] == 1
    keep = r <= a.r_max if a.r_max else np.ones_like(r, dtype=bool)
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 8))
    for axis, name, scale, label in ((ax[0], "pressure", 1e-6, "pressure [MPa]"),
                                     (ax[1], "density", 1.0, "density [kg/m³]"),
                                     (ax[2], "velocity", 1.0, "radial velocity [m/s]")):
        axis.plot(r[keep], d[name][keep] * scale, "-", lw=1, color="k")
        axis.plot(r[keep & gas], d[name][keep & gas] * scale, ".", ms=2, color="tab:red", label="products")
        axis.set_ylabel(label)
        axis.grid(alpha=0.3)
    r0 = r[gas].max() if gas.any() else 0.0
    for axis in ax:
        axis.axvline(r0, color="tab:red", lw=0.8, ls="--")
    ax[0].legend()
    ax[2].set_xlabel("r [m]")
    ax[0].set_title(f"state at the transition (products to r = {r0:.4f} m)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    print(a.out)


if __name__ == "__main__":
    main()
