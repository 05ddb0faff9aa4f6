#!/usr/bin/python3
"""Largest stable omega*dt of the DEM's step (symplectic Euler) for one damped linear contact, by
damping ratio, with the dashpot explicit (the step's start velocity) and implicit (its end
velocity, implicit_dashpot): the spectral radius of one step's amplification matrix.
docs/benchmarks.md section 7 (2026-12-22) uses it to read the time-step study."""
import numpy as np


def spectral_radius(h, zeta, implicit=False):
    if implicit:  # omega = 1: v' = v + h (-x - 2 zeta v'), x' = x + h v'
        c = 1 / (1 + 2 * zeta * h)
        a = np.array([[1 - h * h * c, h * c], [-h * c, c]])
    else:  # omega = 1: v' = v + h (-x - 2 zeta v), x' = x + h v'
        a = np.array([[1 - h * h, h * (1 - 2 * zeta * h)], [-h, 1 - 2 * zeta * h]])
    return max(abs(np.linalg.eigvals(a)))


def stable_limit(zeta, implicit=False, lo=1e-3, hi=16.0):
    for _ in range(60):  # bisection on the first loss of stability
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if spectral_radius(mid, zeta, implicit) <= 1 + 1e-12 else (lo, mid)
    return lo


if __name__ == "__main__":
    print("zeta  largest stable omega*dt: explicit dashpot, implicit dashpot")
    for zeta in (0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0):
        print(f"{zeta:4.2f}  {stable_limit(zeta):.4f}  {stable_limit(zeta, True):.4f}")
