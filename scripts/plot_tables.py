#!/usr/bin/python3
"""Pictures of the shipped DEM tables (docs/img/pictures.tsv draws them):

  scripts/plot_tables.py g_vs_st OUT.png        g against St, one line per shape of both tables,
                                                beside the experiment rows
  scripts/plot_tables.py g_vs_chi_by_st OUT.png g against chi at each St node, both families,
                                                beside Eq. (11)

Each node is drawn with its standard error, g_std / sqrt(n_runs). The tables are
tables/dem_dendritic.v2.csv and tables/dem_globular.v2.csv (spheres, chi = 1, are in both);
the experiment rows docs/validation/experiments.csv (the paper's Fig. 9 / Sec. V B numbers and
the calibrated DEM's runs of those experiments); Eq. (11) of the paper from its three
coefficients. Needs python3-matplotlib (/usr/bin/python3).
"""
import collections
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), ".."))
TABLES = {"dendritic": "tables/dem_dendritic.v2.csv", "globular": "tables/dem_globular.v2.csv"}
EXPERIMENTS = "docs/validation/experiments.csv"


def read_table(rel):
    """{chi: [(log10_st, g, se)]} of one shipped table."""
    nodes = collections.defaultdict(list)
    with open(os.path.join(ROOT, rel)) as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        for lineno, r in enumerate(rows, 2):
            try:
                se = float(r["g_std"]) / math.sqrt(float(r["n_runs"]))
                nodes[round(float(r["chi"]), 6)].append((float(r["log10_st"]), float(r["g"]), se))
            except (KeyError, ValueError, ZeroDivisionError) as e:
                sys.exit(f"{rel}: data row {lineno}: {e}")
    return {chi: sorted(v) for chi, v in nodes.items()}


def eq11(chi):
    # Eq. (11) of the paper, its low-St frictionless DEM correlation.
    return 0.616 + 0.084 * (1 - chi) - 1.340 * (1 - chi) ** 2


def g_vs_st(out):
    fig, ax = plt.subplots(figsize=(10, 5.5))
    cmap = plt.get_cmap("viridis")
    tables = {fam: read_table(rel) for fam, rel in TABLES.items()}
    shapes = sorted({(chi, fam if chi < 0.999 else "sphere") for fam, t in tables.items() for chi in t})
    for k, (chi, fam) in enumerate(shapes):
        pts = tables["dendritic" if fam == "sphere" else fam][chi]
        ax.errorbar([10 ** p[0] for p in pts], [p[1] for p in pts], yerr=[p[2] for p in pts],
                    fmt="s--" if fam == "globular" else "o-", ms=3.5, capsize=2, lw=1,
                    color=cmap(k / max(1, len(shapes) - 1)), label=f"{fam}, chi = {chi:.3f}")
    exp_rows = list(csv.DictReader(open(os.path.join(ROOT, EXPERIMENTS))))
    for shape, colour in (("sphere", "tab:red"), ("dendrite45", "tab:orange")):
        e = [r for r in exp_rows if r["shape"] == shape and r["g_exp"]]
        ax.errorbar([float(r["st"]) for r in e], [float(r["g_exp"]) for r in e], yerr=[float(r["g_exp_err"]) for r in e],
                    fmt="*", color=colour, ms=12, capsize=3, label=f"{shape}: experiment (paper, Sec. V B)")
    ax.set_xscale("log")
    ax.set_xlabel("St (Eq. 9)")
    ax.set_ylabel("g (Voronoi, in Omega), node mean ± se")
    ax.set_title("Shipped DEM tables: packing fraction against Stokes number")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def g_vs_chi_by_st(out):
    fig, ax = plt.subplots(figsize=(10, 5.5))
    tables = {fam: read_table(rel) for fam, rel in TABLES.items()}
    sts = sorted({p[0] for t in tables.values() for v in t.values() for p in v})
    for k, lst in enumerate(sts):
        colour = plt.get_cmap("plasma")(k / max(1, len(sts) - 1))
        for fam, style in (("dendritic", "o-"), ("globular", "s--")):
            pts = sorted((chi, g, se) for chi, v in tables[fam].items() for (l, g, se) in v if abs(l - lst) < 1e-6)
            if len(pts) < 2:
                continue
            ax.errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=[p[2] for p in pts], fmt=style, ms=3.5,
                        capsize=2, lw=1, color=colour, label=f"{fam}, St = {10 ** lst:.3g}")
    chi = [0.5 + 0.005 * i for i in range(101)]
    ax.plot(chi, [eq11(c) for c in chi], "k:", lw=2, label="Eq. (11), correlation")
    ax.set_xlabel("chi = d_env / l_env")
    ax.set_ylabel("g (Voronoi, in Omega), node mean ± se")
    ax.set_title("Shipped DEM tables: packing fraction against shape at each St node")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1), ncol=1)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    kinds = {"g_vs_st": g_vs_st, "g_vs_chi_by_st": g_vs_chi_by_st}
    if len(sys.argv) != 3 or sys.argv[1] not in kinds:
        sys.exit(__doc__)
    kinds[sys.argv[1]](sys.argv[2])
