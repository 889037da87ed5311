#!/usr/bin/python3
"""What the quick start's explosion run found (scripts/quickstart): from the run folder's
transition.json and bubble.csv, the shock stage's hand-over (t*, P0, R0), the bubble it sized
(Rmax by the three estimates, P(Rmax)), and the first bubble period from the detonation
(t* + Keller-Miksis's time to Rmax + the bubble stage's first volume minimum) against Willis's
empirical 2.11 W^(1/3) / (D + 10)^(5/6) and against Keller-Miksis (docs/validation.md "Bubble
pulsation", the same figures as tools/pulsation_table.py).

usage: /usr/bin/python3 tools/quickstart_summary.py RUN [--uwx-rp build/app/uwx-rp]
"""
import argparse
import json
import os

import numpy as np

from pulsation_table import extrema, keller_miksis


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run")
    ap.add_argument("--uwx-rp", default="build/app/uwx-rp")
    a = ap.parse_args()
    with open(os.path.join(a.run, "transition.json")) as f:
        j = json.load(f)
    d = np.genfromtxt(os.path.join(a.run, "bubble.csv"), delimiter=",", names=True)
    e = extrema(d["t"], (d["volume"] / d["volume"][0]) ** (1.0 / 3.0))
    km = keller_miksis(a.uwx_rp, j)
    t0 = j["t_star"] + j["half_period_KM"]
    period, period_km, willis = t0 + e["t_min"], t0 + km["t_min"], 2.0 * j["half_period_empirical"]
    print("%.0f g of TNT at %.1f m depth:" % (1e3 * j["charge_mass"], j["depth"]))
    print("  shock stage -> bubble at t* = %.1f us: P0 = %.1f MPa, R0 = %.2f cm" %
          (1e6 * j["t_star"], 1e-6 * j["P0"], 1e2 * j["R0"]))
    print("  bubble: Rmax = %.3f m (%s; Rayleigh-Plesset %.3f, empirical %.3f), P(Rmax) = %.0f Pa"
          % (j["Rmax_used"], j["Rmax_choice"].replace("_", "-"), j["Rmax_RP"],
             j["Rmax_empirical"], j["P_Rmax"]))
    print("  first bubble period: %.4f s from the detonation; Willis 2.11 W^(1/3)/(D+10)^(5/6) ="
          " %.4f s (%+.1f %%), Keller-Miksis %.4f s (%+.1f %%)" %
          (period, willis, 100 * (period / willis - 1), period_km, 100 * (period / period_km - 1)))


if __name__ == "__main__":
    main()
