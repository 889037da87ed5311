#!/usr/bin/python3
"""The pulsation figures of explosion runs (uwx inputs/tnt*.yaml): from each run folder's
bubble.csv and transition.json, the bubble stage's first volume minimum, the first period from
the detonation (t* + Keller-Miksis's time from R0 to Rmax + the bubble stage's t_min) against
Willis's empirical period and against Keller-Miksis, R_min/Rmax against Keller-Miksis from the
bubble stage's own start (Rmax at rest, P(Rmax), the depth; `uwx-rp --keller-miksis`), the
rebound maximum, the second minimum and the largest count of cavitating particles. One
Markdown row per run (docs/validation.md "Bubble pulsation").

usage: /usr/bin/python3 tools/pulsation_table.py [--uwx-rp build/app/uwx-rp] RUN[=LABEL] ...
"""
import argparse
import json
import os
import re
import subprocess

import numpy as np


def keller_miksis_command(uwx_rp, j):
    """uwx-rp's Keller-Miksis from the bubble stage's start: Rmax at rest at P(Rmax), at the depth
    of transition.json `j`."""
    return [uwx_rp, "--P0", repr(j["P_Rmax"]), "--R0", repr(j["Rmax_used"]), "--depth",
            repr(j["depth"]), "--keller-miksis", "--c", repr(j.get("sound_speed", 1500.0))]


def keller_miksis(uwx_rp, j):
    """t_min and R_min of Keller-Miksis from the bubble stage's start."""
    out = subprocess.run(keller_miksis_command(uwx_rp, j), check=True, capture_output=True,
                         text=True).stdout
    row = {}
    for key in ("t_min", "R_min"):
        m = re.search(r"^%s \[.\]\s+(\S+)\s+(\S+)" % key, out, re.M)
        row[key] = float(m.group(2))  # the Keller-Miksis column
    return row


def extrema(t, r, delta=0.02):
    """The first minimum, the next maximum (the rebound) and the next minimum of R/Rmax, each
    confirmed once R has moved `delta` away from it (hysteresis: the noise of the radius at the
    lattice's resolution makes no extremum)."""
    found, want_min = [], True
    best = 0
    for k in range(1, len(r)):
        if (r[k] < r[best]) if want_min else (r[k] > r[best]):
            best = k
        elif (r[k] > r[best] + delta) if want_min else (r[k] < r[best] - delta):
            found.append(best)
            want_min = not want_min
            best = k
    if len(found) == 1 and best > found[0]:
        found.append(int(np.argmax(r[found[0]:])) + found[0])  # a run that stopped at the rebound
    res = {}
    for key, k in zip(("min", "reb", "min2"), found):
        res["t_" + key], res["r_" + key] = t[k], r[k]
    return res


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--uwx-rp", default="build/app/uwx-rp")
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    print("| run | bubble-stage t_min [s] (KM) | first period [s] | vs Willis | vs KM | "
          "R_min/Rmax (KM) | rebound: t [s], R/Rmax | second minimum: t [s], R/Rmax | "
          "cavitating, most |")
    print("|---|---|---|---|---|---|---|---|---|")
    for spec in a.runs:
        run, _, label = spec.partition("=")
        d = np.genfromtxt(os.path.join(run, "bubble.csv"), delimiter=",", names=True)
        with open(os.path.join(run, "transition.json")) as f:
            j = json.load(f)
        r = (d["volume"] / d["volume"][0]) ** (1.0 / 3.0)  # R/Rmax, the lattice's Rmax
        e = extrema(d["t"], r)
        km = keller_miksis(a.uwx_rp, j)
        t0 = j["t_star"] + j["half_period_KM"]
        period = t0 + e["t_min"]
        period_km = t0 + km["t_min"]
        willis = 2.0 * j["half_period_empirical"]
        reb = "%.4f, %.3f" % (e["t_reb"], e["r_reb"]) if "t_reb" in e else "—"
        min2 = "%.4f, %.3f" % (e["t_min2"], e["r_min2"]) if "t_min2" in e else "—"
        cav = "%d" % d["cavitating"].max() if "cavitating" in d.dtype.names else "—"
        print("| %s | %.5f (%.5f) | %.5f | %+.1f %% | %+.1f %% | %.3f (%.3f) | %s | %s | %s |"
              % (label or os.path.basename(run.rstrip("/")), e["t_min"], km["t_min"], period,
                 100 * (period / willis - 1), 100 * (period / period_km - 1), e["r_min"],
                 km["R_min"] / j["Rmax_used"], reb, min2, cav))


if __name__ == "__main__":
    main()
