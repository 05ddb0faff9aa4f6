#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The CLI prints a node of the built-in dendritic table to every bit (--digits 17): at each node
of tables/dem_dendritic.v2.csv (the shipped file the library compiles in) the printed g, read
back as a double, is the file's g exactly; so is g_std.

  cli_full_precision.py GRAINPACK SOURCE_DIR"""
import csv
import os
import re
import subprocess
import sys


def main():
    grainpack, src = sys.argv[1:3]
    path = os.path.join(src, "tables", "dem_dendritic.v2.csv")
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    failures = []
    for r in rows:
        st = repr(10 ** float(r["log10_st"]))
        out = subprocess.run([grainpack, "lookup", "--family", "dendritic", "--chi", r["chi"], "--st", st, "--digits", "17"],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
        g = re.search(r"\bg=(\S+)", out)
        sd = re.search(r"\bg_std=(\S+)", out)
        if not g or float(g.group(1)) != float(r["g"]) or not sd or float(sd.group(1)) != float(r["g_std"]):
            failures.append(f"chi {r['chi']}, St {st}: the file says g {r['g']}, g_std {r['g_std']}; the CLI printed: {out.strip()}")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(rows) - len(failures)} of {len(rows)} nodes printed to every bit")
    return 1 if failures or not rows else 0


if __name__ == "__main__":
    sys.exit(main())
