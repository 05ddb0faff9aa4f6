#!/usr/bin/python3
"""The leave-one-out report of `grainpack table loo` gathered by St node and by chi row.

usage: scripts/loo_by_node.py LOO_MARKDOWN   (the output of grainpack table loo TABLE)

For each St node (the St-column removals) and each chi row (the chi-row removals): the number of
leave-one-out errors, their rms, the rms of the replica noise each carries, mean z^2 (1 where the
errors are noise only) and the interpolation's own error beyond the noise,
sqrt(max(0, mean e^2 - mean noise^2)). A node whose mean z^2 stands well above 1 is one where
the interpolant misses the data by more than the replicas scatter. Judged as every check of a
table: each error within 2 of its noise sd, and chi^2 = sum z^2 over the node's errors against
chi^2 with one degree of freedom an error (p >= 0.05 passes); the same over each axis.
"""
import collections
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from table_stats import chi2_survival  # noqa: E402

rows = collections.defaultdict(list)  # (axis, key) -> [(e, noise sd)]
for line in open(sys.argv[1]):
    c = [x.strip() for x in line.strip().strip("|").split("|")]
    if len(c) != 9 or not c[0][:1].isdigit():
        continue
    chi, lst = c[0], c[1]
    noise = [x.strip() for x in c[7].split(",")]
    for axis, key, err, sd in (("without its St column, by St node", lst, c[6], noise[1]), ("without its chi row, by chi row", chi, c[5], noise[0])):
        if err == "–" or sd == "–":
            continue
        rows[(axis, key)].append((float(err.split()[0]), float(sd)))

for axis in ("without its St column, by St node", "without its chi row, by chi row"):
    keys = sorted((k for a, k in rows if a == axis), key=float)
    if not keys:
        continue
    print(f"\n{axis}:\n")
    print("| node | errors | rms error | rms noise | mean z² | own error | beyond 2 noise sd | χ² (p) |")
    print("|---|---|---|---|---|---|---|---|")
    total, count, beyond = 0.0, 0, 0
    for k in keys:
        v = rows[(axis, k)]
        e2 = sum(e * e for e, _ in v) / len(v)
        n2 = sum(s * s for _, s in v) / len(v)
        chi2 = sum(e * e / (s * s) for e, s in v if s > 0)
        out = sum(abs(e) > 2 * s for e, s in v)
        total, count, beyond = total + chi2, count + len(v), beyond + out
        print(f"| {k} | {len(v)} | {math.sqrt(e2):.4f} | {math.sqrt(n2):.4f} | {chi2 / len(v):.2f} | {math.sqrt(max(0.0, e2 - n2)):.4f} | "
              f"{out} | {chi2:.1f} ({chi2_survival(chi2, len(v)):.2f}) |")
    p = chi2_survival(total, count)
    print(f"\nover the axis: {count} errors, {beyond} beyond 2 noise sd (expected by chance ~{0.046 * count:.1f}), "
          f"χ² = {total:.1f}, p = {p:.3f}: {'noise only' if p >= 0.05 else '**more than noise**'}")
