#!/usr/bin/python3
"""Free-field shock runs of uwx (inputs/shock_2d.yaml, inputs/shock_3d_sphere.yaml,
inputs/shock_1d_spherical.yaml; docs/validation.md "Free field 2D", "Spherical charge 3D" and
"Spherical charge, 1D spherical"): the peak pressure Pm, arrival
time and decay constant theta (time from the peak to Pm/e, as lib/diag/shock_signal.hpp) at each
gauge of gauges.csv, against the empirical similitude laws Pm = K (W^(1/3)/R)^a,
theta = K_T W^(1/3) (W^(1/3)/R)^b (Cole 1948; Zamyshlyayev & Yakovlev 1967 as commonly quoted;
lib/bubble/empirical.hpp). The charge centre is the origin; R = |x_gauge|.

usage:
  /usr/bin/python3 tools/free_field.py table RUN [RUN ...]
      one row per run and gauge (markdown); W is the lattice mass of the charge (the explosive
      particles of the first output, times the symmetry factor 2^D for a charge in the corner).
  /usr/bin/python3 tools/free_field.py plot OUT.png RUN [RUN ...]
      gauge pressure against time, with the Cole curve Pm exp(-(t - t_a)/theta) from the
      computed arrival t_a.
"""
import math
import os
import sys

import numpy as np
import yaml

from xdmf_series import index_of, read, series  # noqa: E402  (tools/xdmf_series.py)

RHO_TNT = 1630.0
COLE = (52.16e6, 1.13, 92.5e-6, -0.22)  # kColeTnt
ZAM_NEAR = (44.1e6, 1.5, 84.0e-6, -0.23)  # kZamyshlyayevNear, 6 <= R/R0 < 12
ZAM_FAR = (52.4e6, 1.13, 84.0e-6, -0.23)  # kZamyshlyayevFar (= Geers-Hunter), 12 <= R/R0 <= 240


def law_peak(law, w, r):
    return law[0] * (w ** (1 / 3) / r) ** law[1]


def law_theta(law, w, r):
    return law[2] * w ** (1 / 3) * (w ** (1 / 3) / r) ** law[3]


def analyse(t, p):
    """Pm, t_peak, t_arrival (Pm/2 crossing before the peak), theta (as diag/shock_signal.hpp)."""
    k = int(np.nanargmax(p))
    pm = p[k]
    ta = math.nan
    for j in range(k, 0, -1):
        if p[j - 1] < 0.5 * pm:
            ta = t[j - 1] + (0.5 * pm - p[j - 1]) / (p[j] - p[j - 1]) * (t[j] - t[j - 1])
            break
    theta = math.nan
    for j in range(k + 1, len(t)):
        if p[j] <= pm / math.e:
            theta = t[j - 1] + (pm / math.e - p[j - 1]) / (p[j] - p[j - 1]) * (t[j] - t[j - 1]) - t[k]
            break
    return pm, t[k], ta, theta


def load_run(run):
    cfg = yaml.safe_load(open(os.path.join(run, "config.resolved.yaml")))
    d = np.genfromtxt(os.path.join(run, "gauges.csv"), delimiter=",", names=True)
    dim = cfg["dimension"]
    dx = float(cfg["particles"]["spacing"])
    _, items = series(index_of(run))[0]
    mat = read(items["material"])
    n_expl = int(np.sum(mat == 0))  # material 0: tnt
    n_all = len(read(items["pressure"]))
    if cfg["domain"].get("geometry") == "spherical":  # 1D shells: W = sum 4 pi r^2 rho0 dx
        r = np.asarray(read(items["position"]))[:, 0]
        w = float(np.sum(4 * math.pi * r[mat == 0] ** 2 * RHO_TNT * dx))
        dim = 3  # the laws of a spherical charge
    else:
        sym = 2 ** dim  # the charge sits in the corner of the modelled 1/2^D of the domain
        w = sym * n_expl * RHO_TNT * dx**dim  # kg (2D: kg per metre)
    gauges = {g["name"]: np.array(g["x"], float) for g in cfg.get("gauges", [])}
    return cfg, d, dim, dx, w, n_expl, n_all, gauges


def charges(dim, w):
    """[(R0, W for the law, label)]: 3D the lattice charge; 2D (w per metre of the prism) the
    sphere of the radius of the circle of the square's area, and the mass of 1 m of the prism."""
    if dim == 3:
        return [((3 * w / (4 * math.pi * RHO_TNT)) ** (1 / 3), w, "")]
    r_eq = math.sqrt(w / (RHO_TNT * math.pi))
    return [(r_eq, 4 / 3 * math.pi * r_eq**3 * RHO_TNT, "(sphere R_eq)"), (r_eq, w * 1.0, "(1 m of prism)")]


def table(runs):
    print("| case | dx [mm] | particles (modelled) | W [g] | gauge | R [m] | R/R0 | Pm SPH [MPa] "
          "| Pm Cole [MPa] | err | Pm Zam. [MPa] | err | theta SPH [us] | theta Cole [us] | "
          "theta Zam. [us] | arrival [us] | (R-R0)/1500 m/s [us] |")
    print("|" + "---|" * 17)
    for run in runs:
        cfg, d, dim, dx, w, n_expl, n_all, gauges = load_run(run)
        for name, x in gauges.items():
            for r0, w_law, label in charges(dim, w):
              r = float(np.linalg.norm(x))
              pm, tp, ta, th = analyse(d["t"], d[name])
              pc, tc = law_peak(COLE, w_law, r), law_theta(COLE, w_law, r)
              zl = ZAM_NEAR if r / r0 < 12 else ZAM_FAR
              pz, tz = law_peak(zl, w_law, r), law_theta(zl, w_law, r)
              print(f"| {cfg['case']} {label} | {dx * 1e3:.2f} | {n_all} | {w_law * 1e3:.1f} | {name} | {r:.3f} | "
                    f"{r / r0:.1f} | {pm / 1e6:.2f} | {pc / 1e6:.2f} | {pm / pc - 1:+.0%} | {pz / 1e6:.2f} | "
                    f"{pm / pz - 1:+.0%} | {th * 1e6:.1f} | {tc * 1e6:.1f} | {tz * 1e6:.1f} | {ta * 1e6:.1f} | "
                    f"{(r - r0) / 1500 * 1e6:.1f} |")


def plot(out, runs):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(load_run(runs[0])[7])
    fig, axes = plt.subplots(len(names), 1, figsize=(7, 2.3 * len(names)), sharex=True)
    for run in runs:
        cfg, d, dim, dx, w, _, n_all, gauges = load_run(run)
        for ax, name in zip(axes, names):
            ax.plot(d["t"] * 1e6, d[name] / 1e6, label=f"SPH dx = {dx * 1e3:.2f} mm ({n_all} particles)")
            if run == runs[-1]:
                r = float(np.linalg.norm(gauges[name]))
                _, _, ta, _ = analyse(d["t"], d[name])
                tt = np.linspace(ta, d["t"][-1], 200)
                for (r0, w_law, label), style in zip(charges(dim, w), ["k--", "r--"]):
                    pc, tc = law_peak(COLE, w_law, r), law_theta(COLE, w_law, r)
                    ax.plot(tt * 1e6, pc * np.exp(-(tt - ta) / tc) / 1e6, style, label=f"Cole {label}")
                    zl = ZAM_NEAR if r / r0 < 12 else ZAM_FAR
                    pz, tz = law_peak(zl, w_law, r), law_theta(zl, w_law, r)
                    ax.plot(tt * 1e6, pz * np.exp(-(tt - ta) / tz) / 1e6, style[0] + ":", label=f"Zamyshlyayev {label}")
                ax.set_title(f"{name}: R = {r:.3f} m = {r / r0:.1f} R0", fontsize=9)
            ax.set_ylabel("p [MPa]")
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("t [us]")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "table":
        table(sys.argv[2:])
    elif len(sys.argv) >= 4 and sys.argv[1] == "plot":
        plot(sys.argv[2], sys.argv[3:])
    else:
        sys.exit(__doc__)
