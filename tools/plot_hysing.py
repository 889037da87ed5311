#!/usr/bin/python3
"""Rising bubble (Hysing et al. 2009 test case 1): y_c(t), v_c(t) and circularity(t) of uwx runs
against the MooNMD level-4 reference series, and a table of the benchmark quantities.

usage: /usr/bin/python3 tools/plot_hysing.py OUT.png LABEL=RUN/bubble.csv [LABEL=...]
           [--reference MooNMD_L4_timeseries.csv]
The reference series (t, -, circularity, y_c, v_c after two header lines) is the FeatFlow
benchmark's level-4 MooNMD file (featflow.de, "Rising bubble"); without --reference only the
runs are drawn and the table uses the reference values below.
Prints, per run: y_c at the last row (t = 3), the largest v_c and its time (raw, and of the
running mean over 0.2 time units, which removes the acoustic sloshing), the smallest
circularity and its time, each with its relative error against the reference values
(y_c(3) = 1.0818, v_max = 0.2417 at t = 0.9239, circularity min 0.9013 at t = 1.8999).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

REF = {"y_c3": 1.0818, "v_max": 0.2417, "t_v_max": 0.9239, "c_min": 0.9013, "t_c_min": 1.8999}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+", metavar="LABEL=bubble.csv")
    ap.add_argument("--reference", help="the MooNMD level-4 time series (CSV)")
    a = ap.parse_args()
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
    ref = None
    if a.reference:
        ref = np.genfromtxt(a.reference, delimiter=",", skip_header=2)  # t, -, circularity, y_c, v_c
    for k, (col, name) in enumerate([(3, "y_c"), (4, "v_c"), (2, "circularity")]):
        if ref is not None:
            ax[k].plot(ref[:, 0], ref[:, col], "k-", lw=2.5, alpha=0.5,
                       label="Hysing et al. 2009 (MooNMD L4)")
        ax[k].set_xlabel("t")
        ax[k].set_ylabel(name)
    print("| run | y_c(3) | err | v_max (t) | err | v_max, 0.2 running mean (t) | err | circularity min (t) | err |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for spec in a.runs:
        label, path = spec.split("=", 1)
        d = np.genfromtxt(path, delimiter=",", names=True)
        t = d["t"]
        ax[0].plot(t, d["y_c"], label=label)
        ax[1].plot(t, d["v_c"], lw=0.8, label=label)
        ax[2].plot(t, d["circularity"], label=label)
        i, j = np.argmax(d["v_c"]), np.argmin(d["circularity"])
        y3 = d["y_c"][-1]
        # The running mean over 0.2 time units removes the acoustic sloshing of the weakly
        # compressible run (period about 2 x width / c).
        w = max(1, int(round(0.2 / np.median(np.diff(t)))))
        vm = np.convolve(d["v_c"], np.ones(w) / w, mode="same")
        vm[: w // 2] = vm[-(w // 2):] = np.nan
        mean = "– (the run is shorter than the mean's window) | –"
        if np.isfinite(vm).any():
            k = np.nanargmax(vm)
            mean = f"{vm[k]:.4f} ({t[k]:.2f}) | {100 * (vm[k] / REF['v_max'] - 1):+.1f} %"
        print(f"| {label} | {y3:.4f} | {100 * (y3 / REF['y_c3'] - 1):+.1f} % | "
              f"{d['v_c'][i]:.4f} ({t[i]:.2f}) | {100 * (d['v_c'][i] / REF['v_max'] - 1):+.1f} % | "
              f"{mean} | "
              f"{d['circularity'][j]:.4f} ({t[j]:.2f}) | "
              f"{100 * (d['circularity'][j] / REF['c_min'] - 1):+.1f} % |")
    for x in ax:
        x.grid(alpha=0.3)
    ax[1].legend(fontsize=8)
    fig.suptitle("Rising bubble, Hysing et al. 2009 test case 1")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
