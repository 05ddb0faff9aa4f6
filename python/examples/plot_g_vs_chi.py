#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""g(chi) at several Stokes numbers from a grainpack table (the built-in one by default), with
Eq. (11) beside it:  python3 plot_g_vs_chi.py [--table FILE] [--out g_vs_chi.png]"""
import argparse

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

import grainpack

matplotlib.use("Agg")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--table", help="a grainpack table file (default: the built-in table)")
    ap.add_argument("--out", default="g_vs_chi.png")
    a = ap.parse_args()
    t = grainpack.Table(a.table) if a.table else grainpack.Table.builtin()
    r = t.range
    chi = np.linspace(r["chi_min"], r["chi_max"], 200)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for st in np.logspace(np.log10(r["st_min"]), np.log10(r["st_max"]), 4):
        ax.plot(chi, t.packing_fraction(chi, st), label=f"table, St = {st:.3g}")
    ax.plot(chi, [grainpack.correlation_eq11(c)[0] for c in chi], "k--", label="Eq. (11) (correlation)")
    ax.set_xlabel("chi = d_env / l_env")
    ax.set_ylabel("envelope packing fraction g")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
