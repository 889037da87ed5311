#!/usr/bin/python3
"""The resolution study of the bubble collapse (docs/validation.md "Bubble collapse"): for each
uwx run folder of inputs/bubble_collapse_rp.yaml (or a variant, e.g. another dx or the thesis's
gas law), the SPH radius's first minimum and its rebound maximum from bubble.csv, against
Rayleigh-Plesset and Keller-Miksis from the case's own start (Rmax at rest, P(Rmax), the depth:
`uwx-rp --keller-miksis`). One Markdown row per run.

The case models one octant without output.bubble_symmetry, so R = (3 * 8 V / (4 pi))^(1/3)
(--copies 8); a case with bubble_symmetry writes the whole bubble's volume (--copies 1).

usage: /usr/bin/python3 tools/collapse_table.py [--uwx-rp build/app/uwx-rp] [--P0 5946.2]
           [--R0 0.564057] [--depth 3.5] [--copies 8] RUN[=LABEL] ...
"""
import argparse
import math
import os
import re
import subprocess

import numpy as np

from pulsation_table import extrema


def references(a):
    """t_min, R_min and the rebound maximum of Rayleigh-Plesset and Keller-Miksis (c = 1500)."""
    out = subprocess.run([a.uwx_rp, "--P0", repr(a.P0), "--R0", repr(a.R0), "--depth",
                          repr(a.depth), "--keller-miksis", "--c", "1500"],
                         check=True, capture_output=True, text=True).stdout
    ref = {}
    for key, name in (("t_min", "t_min"), ("r_min", "R_min"), ("r_max", "Rmax")):
        m = re.search(r"^%s \[.\]\s+(\S+)\s+(\S+)" % name, out, re.M)
        ref["rp_" + key], ref["km_" + key] = float(m.group(1)), float(m.group(2))
    return ref


def spacing(run):
    """particles.spacing of the run's config.resolved.yaml."""
    with open(os.path.join(run, "config.resolved.yaml")) as f:
        text = f.read()
    m = re.search(r"^particles:\n(?:  .*\n)*?  spacing: (\S+)", text, re.M)
    return float(m.group(1)) if m else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--uwx-rp", default="build/app/uwx-rp")
    ap.add_argument("--P0", type=float, default=5946.2, help="gas pressure at Rmax [Pa]")
    ap.add_argument("--R0", type=float, default=0.564057, help="Rmax [m]")
    ap.add_argument("--depth", type=float, default=3.5)
    ap.add_argument("--copies", type=float, default=8.0,
                    help="the bubble is this many times the modelled gas (8: an octant)")
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    ref = references(a)
    print("RP: t_min %.5f s, R_min %.4f m; KM: t_min %.5f s, R_min %.4f m, rebound %.4f m"
          % (ref["rp_t_min"], ref["rp_r_min"], ref["km_t_min"], ref["km_r_min"], ref["km_r_max"]))
    print("| run | dx [m] | t_min [s] | vs RP | vs KM | R_min [m] | rebound: t [s], R [m] | "
          "rebound vs RP's Rmax | vs KM |")
    print("|---|---|---|---|---|---|---|---|---|")
    for spec in a.runs:
        run, _, label = spec.partition("=")
        d = np.genfromtxt(os.path.join(run, "bubble.csv"), delimiter=",", names=True)
        r = np.cbrt(3.0 * a.copies * d["volume"] / (4.0 * math.pi))
        e = extrema(d["t"], r / r[0])
        if "t_min" not in e:
            print("| %s | %g | no minimum yet (t = %.4f s) | | | | | | |"
                  % (label or run, spacing(run), d["t"][-1]))
            continue
        t_min, r_min = e["t_min"], e["r_min"] * r[0]
        reb = "–"
        vs_rp = vs_km = "–"
        if "t_reb" in e:
            r_reb = e["r_reb"] * r[0]
            reb = "%.4f, %.4f" % (e["t_reb"], r_reb)
            vs_rp = "%+.1f %%" % (100 * (r_reb / ref["rp_r_max"] - 1))
            vs_km = "%+.1f %%" % (100 * (r_reb / ref["km_r_max"] - 1))
        print("| %s | %g | %.5f | %+.2f %% | %+.2f %% | %.4f | %s | %s | %s |"
              % (label or run, spacing(run), t_min, 100 * (t_min / ref["rp_t_min"] - 1),
                 100 * (t_min / ref["km_t_min"] - 1), r_min, reb, vs_rp, vs_km))


if __name__ == "__main__":
    main()
