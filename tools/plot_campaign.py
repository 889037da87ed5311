#!/usr/bin/python3
"""The plots of a campaign's table (`uwx-campaign collect` runs this on DIR/campaign.csv): the
first bubble period against W^(1/3)/(D+10)^(5/6) with Willis's line T = 2.11 x (and its
difference from Willis against Rmax/spacing, the bubble's resolution), the maximum
radius the bubble stage started from against (W/(D+10))^(1/3) with the line Rmax = 3.38 x, and
each gauge's peak pressure against W^(1/3)/R with Cole's Pm = 52.16 MPa x^1.13 (lib/bubble/
empirical.hpp's constants; W in kg of TNT, D the depth and R the gauge's distance in m). Runs
that did not finish, or have no charge, are left out. Writes period_willis.png, rmax.png and
(with gauges) peak_cole.png beside the table.

usage: /usr/bin/python3 tools/plot_campaign.py DIR/campaign.csv
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

K_T, K_R = 2.11, 3.38
COLE_P, COLE_N = 52.16e6, 1.13


def number(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return math.nan


MARKERS = "os^vDP*Xhp"


def styles(rows):
    """A colour per charge mass and a marker per depth, so that nine runs need no labels."""
    masses = sorted({number(r, "charge_mass") for r in rows})
    depths = sorted({number(r, "depth") for r in rows})
    return [("C%d" % masses.index(number(r, "charge_mass")),
             MARKERS[depths.index(number(r, "depth")) % len(MARKERS)],
             "%.0f g, %.3g m" % (1e3 * number(r, "charge_mass"), number(r, "depth"))) for r in rows]


def scatter_with_line(ax, x, y, style, k, line_label):
    for xi, yi, (colour, marker, label) in zip(x, y, style):
        ax.plot(xi, yi, marker, color=colour, label=label, ms=7)
    lo, hi = 0.0, 1.1 * max(x)
    ax.plot([lo, hi], [k * lo, k * hi], "-", color="k", lw=1, label=line_label)
    ax.set_xlim(lo, hi)
    ax.set_ylim(0, 1.15 * max(max(y), k * hi))
    ax.legend(loc="upper left", fontsize=7, ncol=2)
    ax.grid(alpha=0.3)


def main():
    table = sys.argv[1]
    out = os.path.dirname(os.path.abspath(table))
    with open(table) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "finished"]
    rows = [r for r in rows if math.isfinite(number(r, "charge_mass"))]
    if not rows:
        print("plot_campaign: no finished explosion runs in %s: no plots" % table)
        return
    style = styles(rows)
    w = [number(r, "charge_mass") for r in rows]
    d = [number(r, "depth") for r in rows]

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    x = [wi ** (1 / 3) / (di + 10) ** (5 / 6) for wi, di in zip(w, d)]
    y = [number(r, "first_period") for r in rows]
    scatter_with_line(ax, x, y, style, K_T, "Willis: T = 2.11 W^(1/3)/(D+10)^(5/6)")
    ax.set_xlabel("W^(1/3) / (D + 10)^(5/6)  [kg^(1/3) m^(-5/6)]")
    ax.set_ylabel("first bubble period [s]")
    ax.set_title("First period from the detonation")
    # Its difference from Willis against the resolution of the bubble.
    for r, (colour, marker, label) in zip(rows, style):
        res = number(r, "Rmax_used") / number(r, "spacing")
        ax2.plot(res, 100 * number(r, "period_vs_willis"), marker, color=colour, ms=7, label=label)
    ax2.axhline(0, color="k", lw=1)
    ax2.set_xlabel("Rmax / particle spacing")
    ax2.set_ylabel("first period against Willis's [%]")
    ax2.set_title("The difference against the resolution")
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "period_willis.png"), dpi=130)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4.5))
    x = [(wi / (di + 10)) ** (1 / 3) for wi, di in zip(w, d)]
    y = [number(r, "Rmax_used") for r in rows]
    scatter_with_line(ax, x, y, style, K_R, "Rmax = 3.38 (W/(D+10))^(1/3)")
    ax.set_xlabel("(W / (D + 10))^(1/3)  [(kg/m)^(1/3)]")
    ax.set_ylabel("Rmax the bubble stage starts from [m]")
    ax.set_title("Maximum bubble radius (sized at the transition)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "rmax.png"), dpi=130)
    plt.close(fig)

    gauges = sorted({k[: -len("_peak_pressure")] for k in rows[0] if k.endswith("_peak_pressure")})
    points = []
    for r, wi in zip(rows, w):
        for g in gauges:
            dist, peak = number(r, g + "_distance"), number(r, g + "_peak_pressure")
            if math.isfinite(dist) and math.isfinite(peak) and dist > 0:
                points.append((wi ** (1 / 3) / dist, peak, g))
    written = ["period_willis.png", "rmax.png"]
    if points:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for g in gauges:
            xs = [p[0] for p in points if p[2] == g]
            ys = [p[1] / 1e6 for p in points if p[2] == g]
            ax.loglog(xs, ys, "o", label="gauge " + g)
        xs = sorted(p[0] for p in points)
        grid = [xs[0] * (xs[-1] / xs[0]) ** (k / 50) for k in range(51)] if xs[-1] > xs[0] else xs
        ax.loglog(grid, [COLE_P / 1e6 * x ** COLE_N for x in grid], "-k", lw=1,
                  label="Cole: Pm = 52.16 MPa (W^(1/3)/R)^1.13")
        ax.set_xlabel("W^(1/3) / R  [kg^(1/3)/m]")
        ax.set_ylabel("gauge peak pressure [MPa]")
        ax.set_title("Peak pressure at the gauges")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, which="both")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "peak_cole.png"), dpi=130)
        plt.close(fig)
        written.append("peak_cole.png")
    print("plots: " + ", ".join(os.path.join(out, f) for f in written))


if __name__ == "__main__":
    main()
