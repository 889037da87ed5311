#!/usr/bin/python3
"""1D detonation runs of uwx (inputs/tnt_slab_1d.yaml, inputs/tnt_water_1d.yaml), read through
their XDMF index as ParaView reads them.

usage:
  /usr/bin/python3 tools/plot_tnt_1d.py front RUN.xmf [LO HI]
      pressure front: a line fitted to the position of the pressure peak against time over
      LO <= x <= HI (default 0.02..0.08 m, the middle of the 0.1 m slab); prints the speed, its
      error against D = 6930 m/s, and the mean and largest peak pressure against P_CJ = 21.0 GPa.
  /usr/bin/python3 tools/plot_tnt_1d.py interface RUN.xmf
      water pressure peak in the first microsecond after the CJ wave reaches x = 0.1 m (mean over
      0.1..1.0 us after 0.1/D, as tests/validation/tnt_detonation_test.cpp), against 14.6 GPa.
  /usr/bin/python3 tools/plot_tnt_1d.py plot RUN.xmf OUT.png T1 [T2 ...]
      p(x) at the output times nearest T1, T2, ... [s] against the CJ pressure.
The runs need output.interval small enough for the front fit (e.g. --set output.interval=1e-7).
"""
import os
import sys

import numpy as np

from xdmf_series import read, series  # noqa: E402  (tools/xdmf_series.py)

P_CJ, D_CJ, P_INTERFACE = 21.0e9, 6930.0, 14.6e9


def snapshots(xmf, names):
    for t, items in series(xmf):
        yield t, [read(items[n]) for n in names]


def front(xmf, lo=0.02, hi=0.08):
    ts, xs, ps = [], [], []
    for t, (x, p) in snapshots(xmf, ["position", "pressure"]):
        k = int(np.argmax(p))
        if lo <= x[k, 0] <= hi:
            ts.append(t)
            xs.append(x[k, 0])
            ps.append(p[k])
    speed = np.polyfit(ts, xs, 1)[0]
    print("front speed %.1f m/s (%+.2f%% from D), peak pressure mean %.3f GPa (%+.2f%% from CJ), "
          "max %.3f GPa (%+.2f%%), %d snapshots"
          % (speed, 100 * (speed / D_CJ - 1), np.mean(ps) / 1e9, 100 * (np.mean(ps) / P_CJ - 1),
             np.max(ps) / 1e9, 100 * (np.max(ps) / P_CJ - 1), len(ts)))


def interface(xmf):
    t_hit = 0.1 / D_CJ
    vals, first = [], 0.0
    for t, (p, m) in snapshots(xmf, ["pressure", "material"]):
        if t_hit < t < t_hit + 1e-6:
            pw = p[m == 1].max()
            first = max(first, pw)
            if t > t_hit + 0.1e-6:
                vals.append(pw)
    print("interface pressure %.3f GPa (%+.2f%% from 14.6 GPa), %d snapshots; largest %.3f GPa"
          % (np.mean(vals) / 1e9, 100 * (np.mean(vals) / P_INTERFACE - 1), len(vals), first / 1e9))


def plot(xmf, out, times):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = series(xmf)
    fig, ax = plt.subplots(figsize=(8, 4))
    for t in times:
        tt, items = min(steps, key=lambda s: abs(s[0] - t))
        x = read(items["position"])[:, 0]
        p = read(items["pressure"])
        o = np.argsort(x)
        ax.plot(x[o] * 100, p[o] / 1e9, lw=1.2, label="t = %.1f us" % (tt * 1e6))
    ax.axhline(P_CJ / 1e9, color="k", ls="--", lw=1, label="CJ 21.0 GPa")
    ax.set_xlabel("x [cm]")
    ax.set_ylabel("pressure [GPa]")
    ax.set_title(os.path.basename(xmf) + ": detonation from x = 0 at D = 6930 m/s")
    ax.legend(fontsize=8, loc="upper right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("wrote", out)


def main():
    mode, xmf = sys.argv[1], sys.argv[2]
    if mode == "front":
        front(xmf, *[float(a) for a in sys.argv[3:5]])
    elif mode == "interface":
        interface(xmf)
    elif mode == "plot":
        plot(xmf, sys.argv[3], [float(t) for t in sys.argv[4:]])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
