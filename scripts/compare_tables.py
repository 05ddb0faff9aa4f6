#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Compares two tables of the same quantity made by independent runs (a rebuilt table against the
one it replaces), node by node:

    /usr/bin/python3 scripts/compare_tables.py NEW OLD [GRAINPACK]

A node of NEW that OLD holds (same chi to 1e-6, same log10 St to 1e-6) is compared with OLD's
node; a node OLD lacks (a shape added between OLD's shapes) with OLD's interpolation there
(`grainpack lookup`, the monotone scheme; its sd interpolated). Per node: the difference, the
combined sd sqrt(sd_new^2 + sd_old^2) (a node passes within 2 of it), and z, the difference over
its standard error sqrt(sd_new^2/n_new + sd_old^2/n_old). Over the shared nodes chi^2 = sum z^2
against chi^2 with one degree of freedom a node (p >= 0.05 passes), and the mean difference with
its standard error (a shift common to every node, which chi^2 over many nodes can miss). Exit 1 if
a shared node or the set fails."""
import csv
import io
import math
import subprocess
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from table_stats import chi2_survival  # noqa: E402


def read(path):
    with open(path) as f:
        text = f.read()
    rows = csv.DictReader(io.StringIO("\n".join(l for l in text.splitlines() if not l.startswith("#"))))
    return {(float(r["chi"]), float(r["log10_st"])): (float(r["g"]), float(r["g_std"]), int(r["n_runs"])) for r in rows}


def find(nodes, key):
    for k, v in nodes.items():
        if abs(k[0] - key[0]) < 1e-6 and abs(k[1] - key[1]) < 1e-6:
            return v
    return None


def main():
    new_path, old_path = sys.argv[1:3]
    tool = sys.argv[3] if len(sys.argv) > 3 else "build/tools/grainpack"
    new, old = read(new_path), read(old_path)
    print(f"`{new_path}` against `{old_path}`\n")
    print("| chi | log10 St | new g | new sd (n) | old g | old sd (n) | new − old | combined sd | / combined sd | z | within 2 combined sd |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    chi2, k, misses, diffs, var = 0.0, 0, 0, [], []
    between = []
    for key in sorted(new):
        g, sd, n = new[key]
        o = find(old, key)
        interpolated = o is None
        if interpolated:
            out = subprocess.run([tool, "lookup", "--chi", f"{key[0]:.12g}", "--st", f"{10 ** key[1]:.12g}", "--table", old_path],
                                 capture_output=True, text=True)
            if out.returncode != 0:
                continue
            v = dict(kv.split("=") for kv in out.stdout.split())
            o = (float(v["g"]), float(v["g_std"]), int(v["min_runs"]))
        go, sdo, no = o
        comb = math.hypot(sd, sdo)
        se = math.sqrt(sd * sd / n + sdo * sdo / no)
        z = (g - go) / se
        within = abs(g - go) <= 2 * comb
        if interpolated:
            between.append(z)
        else:
            chi2 += z * z
            k += 1
            misses += not within
            diffs.append(g - go)
            var.append(se * se)
        mark = ("yes" if within else "**no**") + (" (old: interpolated)" if interpolated else "")
        print(f"| {key[0]:.4f} | {key[1]:.3f} | {g:.4f} | {sd:.4f} ({n}) | {go:.4f} | {sdo:.4f} ({no}) | {g - go:+.4f} | {comb:.4f} | "
              f"{(g - go) / comb:+.2f} | {z:+.2f} | {mark} |")
    p = chi2_survival(chi2, k) if k else float("nan")
    mean = sum(diffs) / len(diffs) if diffs else float("nan")
    mean_se = math.sqrt(sum(var)) / len(var) if var else float("nan")
    print(f"\nShared nodes: {k}; chi^2 = {chi2:.1f}, p = {p:.3f} ({'passes' if k and p >= 0.05 else '**fails**'} at p >= 0.05); "
          f"{misses} beyond 2 combined sd; mean new − old {mean:+.4f} ± {mean_se:.4f}.")
    if between:
        print(f"Nodes OLD interpolates (shapes added): {len(between)}, chi^2 = {sum(z * z for z in between):.1f}, "
              f"p = {chi2_survival(sum(z * z for z in between), len(between)):.3f}, mean z {sum(between) / len(between):+.2f}.")
    return 1 if misses or not k or p < 0.05 else 0


if __name__ == "__main__":
    sys.exit(main())
