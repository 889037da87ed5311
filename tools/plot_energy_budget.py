#!/usr/bin/python3
"""Energy budget of bubble-stage runs (bubble_energy.csv, `output.energy: true`) against the
Keller-Miksis bubble (docs/validation.md "Refined collapse").

For each run: the liquid's kinetic energy, the gas's internal energy, the liquid's compression
energy (the far-field layer's work p_b dV included, so negative as the bubble collapses) and the
total, which falls only by the scheme's losses. Keller-Miksis (uwx-rp --keller-miksis --csv: t,
R, Rdot, P_gas) gives the same gas energy, P V / (kappa - 1), and the incompressible liquid's
kinetic energy 2 pi rho R^3 Rdot^2, each divided by --copies (8: the case models an octant).

    /usr/bin/python3 tools/plot_energy_budget.py --km km.csv --out energy.png \
        "refined 0.09 m=runs/ci_rg" "uniform 0.18 m=runs/u18"
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("runs", nargs="+", help="LABEL=FOLDER, the folder holding bubble_energy.csv")
    ap.add_argument("--km", help="uwx-rp --keller-miksis --csv output (t, R, Rdot, P_gas)")
    ap.add_argument("--copies", type=float, default=8.0,
                    help="the bubble is this many times the modelled gas (8: an octant)")
    ap.add_argument("--rho", type=float, default=1000.0, help="liquid density [kg/m^3]")
    ap.add_argument("--kappa", type=float, default=1.25, help="the gas's adiabatic exponent")
    ap.add_argument("--t-max", type=float, default=None, help="last time shown [s]")
    ap.add_argument("--out", default="energy_budget.png")
    a = ap.parse_args()

    fig, ax = plt.subplots(figsize=(9, 5.5))
    styles = ["-", "--", ":", "-."]
    colours = {"liquid_kinetic": "tab:blue", "gas_internal": "tab:red",
               "liquid_compression": "tab:green", "total": "black"}
    names = {"liquid_kinetic": "liquid kinetic", "gas_internal": "gas internal",
             "liquid_compression": "liquid compression", "total": "total"}
    for k, spec in enumerate(a.runs):
        label, folder = spec.split("=", 1)
        e = read_csv(folder.rstrip("/") + "/bubble_energy.csv")
        for col, colour in colours.items():
            ax.plot(e["t"], [v / 1e3 for v in e[col]], styles[k % len(styles)], color=colour,
                    lw=1.4, label=f"{names[col]}, {label}")
    if a.km:
        km = read_csv(a.km)
        t = km["t"]
        vol = [4.0 / 3.0 * math.pi * r ** 3 for r in km["R"]]
        gas = [p * v / (a.kappa - 1.0) / a.copies / 1e3 for p, v in zip(km["P_gas"], vol)]
        kin = [2.0 * math.pi * a.rho * r ** 3 * rd ** 2 / a.copies / 1e3
               for r, rd in zip(km["R"], km["Rdot"])]
        ax.plot(t, gas, color="tab:red", lw=3, alpha=0.3, label="gas internal, Keller-Miksis")
        ax.plot(t, kin, color="tab:blue", lw=3, alpha=0.3,
                label="liquid kinetic, Keller-Miksis (incompressible)")
    if a.t_max:
        ax.set_xlim(0, a.t_max)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("energy of the modelled part [kJ]")
    ax.set_title("Energy budget of the Rayleigh-field collapse")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
