# SPDX-License-Identifier: BSD-3-Clause
"""Statistics shared by the table checks (scripts/table_vs_experiments.py, scripts/compare_tables.py)."""
import math


def chi2_survival(x, k):
    """P(chi^2_k > x) for an integer k >= 1 (closed forms; no scipy on a fresh machine)."""
    if k % 2 == 0:
        term, total = 1.0, 1.0
        for i in range(1, k // 2):
            term *= (x / 2) / i
            total += term
        return math.exp(-x / 2) * total
    q = math.erfc(math.sqrt(x / 2))
    term = math.sqrt(2 * x / math.pi) * math.exp(-x / 2)
    for i in range(1, (k + 1) // 2):
        q += term
        term *= x / (2 * i + 1)
    return q
